#pragma once
// Vocabulary of the engine: 3-vectors and the stress tensor accumulator.
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products
#include <array>

namespace meniscus::dem {

using Vec3 = Eigen::Vector3d;

// Stress-like sum f (x) r as plain data. Only the diagonal and the upper triangle (a <= b:
// xx, xy, xz, yy, yz, zz) are accumulated: the rheology reads sigma_xy and the normal stresses,
// and the pair loop saves three products per contact; the lower triangle stays zero.
struct Tensor3 {
  std::array<double, 9> c{};  // row-major: c[3*a + b] = sum f_a r_b for a <= b
  double& operator()(int a, int b) { return c[3 * a + b]; }
  double operator()(int a, int b) const { return c[3 * a + b]; }
  [[gnu::always_inline]] void add_outer(const Vec3& f, const Vec3& r) {
    c[0] += f[0] * r[0];
    c[1] += f[0] * r[1];
    c[2] += f[0] * r[2];
    c[4] += f[1] * r[1];
    c[5] += f[1] * r[2];
    c[8] += f[2] * r[2];
  }
  Tensor3& operator+=(const Tensor3& o) {
    for (int k = 0; k < 9; ++k) c[k] += o.c[k];
    return *this;
  }
  Tensor3 operator*(double s) const {
    Tensor3 t = *this;
    for (double& v : t.c) v *= s;
    return t;
  }
};

}  // namespace meniscus::dem
