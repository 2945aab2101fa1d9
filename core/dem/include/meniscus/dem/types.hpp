#pragma once
// Vocabulary of the engine: 3-vectors and the stress tensor accumulator.
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products
#include <array>

namespace meniscus::dem {

using Vec3 = Eigen::Vector3d;

// Full (not symmetrised) 3x3 tensor sum f (x) r, kept as 9 doubles so accumulators are plain data.
struct Tensor3 {
  std::array<double, 9> c{};  // row-major: c[3*a + b] = sum f_a r_b
  double& operator()(int a, int b) { return c[3 * a + b]; }
  double operator()(int a, int b) const { return c[3 * a + b]; }
  void add_outer(const Vec3& f, const Vec3& r) {
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) c[3 * a + b] += f[a] * r[b];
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
