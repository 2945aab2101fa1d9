#pragma once
// The dry contact law (Hertz, damping, incremental Mindlin with the Coulomb cap) over a batch of
// touching pairs stored by component, so that the compiler evaluates several contacts per vector
// instruction. Branches become selects; every operation is the one evaluate_pair does, in the
// same order and without contraction, so both give the same bits (tests/unit/dem).
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "pair_force.hpp"

namespace meniscus::dem {

struct ContactBatch {
  static constexpr std::size_t kCapacity = 64;
  std::size_t size = 0;

  // Filled per contact by the pair loop.
  std::array<std::uint32_t, kCapacity> pair, row, col;  // pair index k, grains i and j
  std::array<double, kCapacity> dx, dy, dz;             // r_i - r_j (nearest image)
  std::array<double, kCapacity> radius_i, radius_j, mass_i, mass_j;
  std::array<double, kCapacity> vx, vy, vz;  // u_i - u_j + G d
  std::array<double, kCapacity> wx, wy, wz;  // r_i w_i + r_j w_j
  // The Mindlin spring: read from the history, updated in place.
  std::array<double, kCapacity> ftx, fty, ftz, stiffness;
  // Results: the force on i, n x F_t, and the overlap.
  std::array<double, kCapacity> fx, fy, fz, lx, ly, lz, overlap;

  bool full() const { return size == kCapacity; }

  // One vector into entry m of three component arrays.
  using Column = std::array<double, kCapacity>;
  static void store(Column& x, Column& y, Column& z, std::size_t m, const Vec3& v) {
    x[m] = v.x();
    y[m] = v.y();
    z[m] = v.z();
  }

  // Appends touching pair k = (i, j): d = r_i - r_j, v = u_i - u_j + G d, w = r_i w_i + r_j w_j,
  // and its Mindlin spring (force and previous stiffness).
  void add(std::uint32_t k, std::uint32_t i, std::uint32_t j, const Vec3& d, double r_i, double r_j,
           double m_i, double m_j, const Vec3& v, const Vec3& w, const Vec3& spring,
           double spring_stiffness) {
    const std::size_t m = size++;
    pair[m] = k;
    row[m] = i;
    col[m] = j;
    store(dx, dy, dz, m, d);
    radius_i[m] = r_i;
    radius_j[m] = r_j;
    mass_i[m] = m_i;
    mass_j[m] = m_j;
    store(vx, vy, vz, m, v);
    store(wx, wy, wz, m, w);
    store(ftx, fty, ftz, m, spring);
    stiffness[m] = spring_stiffness;
  }

  void evaluate(const PairConstants& k) {
    const double two_e = 2.0 * k.effective_modulus;
    const std::size_t count = size;
#pragma omp simd
    for (std::size_t m = 0; m < count; ++m) {
      const double ddx = dx[m], ddy = dy[m], ddz = dz[m];
      const double r2 = ddx * ddx + ddy * ddy + ddz * ddz;
      const double contact = radius_i[m] + radius_j[m];
      const double dist = std::sqrt(r2);
      const double inverse_dist = 1.0 / dist;
      const double nx = ddx * inverse_dist, ny = ddy * inverse_dist, nz = ddz * inverse_dist;
      const double gap = dist - contact;
      const double mass_sum = mass_i[m] + mass_j[m];
      const double inverse = 1.0 / (contact * mass_sum);
      const double r_star = radius_i[m] * radius_j[m] * mass_sum * inverse;
      const double m_star = mass_i[m] * mass_j[m] * contact * inverse;
      const double rvx = vx[m], rvy = vy[m], rvz = vz[m];
      const double v_n = rvx * nx + rvy * ny + rvz * nz;

      const double depth = -gap;
      const double k_n = two_e * std::sqrt(r_star * depth);
      const double f_hertz = (2.0 / 3.0) * k_n * depth;
      const double damping = k.two_zeta * std::sqrt(m_star * k_n);
      const double f_normal = f_hertz - damping * v_n;

      // v_contact = v_rel - (r_i w_i + r_j w_j) x n; v_t its part in the tangent plane.
      const double sx = wx[m], sy = wy[m], sz = wz[m];
      const double cx = rvx - (sy * nz - sz * ny);
      const double cy = rvy - (sz * nx - sx * nz);
      const double cz = rvz - (sx * ny - sy * nx);
      const double c_n = cx * nx + cy * ny + cz * nz;
      const double tx = cx - nx * c_n, ty = cy - ny * c_n, tz = cz - nz * c_n;

      // carry_onto_plane, its three cases as selects.
      double fx_t = ftx[m], fy_t = fty[m], fz_t = ftz[m];
      const double before2 = fx_t * fx_t + fy_t * fy_t + fz_t * fz_t;
      const double along = nx * fx_t + ny * fy_t + nz * fz_t;
      fx_t -= nx * along;
      fy_t -= ny * along;
      fz_t -= nz * along;
      const double removed2 = along * along;
      const double x = removed2 / before2;
      const double after2 = fx_t * fx_t + fy_t * fy_t + fz_t * fz_t;
      const double series = 1.0 + x * (0.5 + 0.375 * x);
      const double exact = after2 > 0 ? std::sqrt(before2 / after2) : 1.0;
      const double carry = before2 == 0 ? 1.0 : (removed2 < 1e-6 * before2 ? series : exact);
      fx_t *= carry;
      fy_t *= carry;
      fz_t *= carry;

      const double k_t = k.tangential_ratio * k_n;
      const double previous = stiffness[m];
      const double soften = k_t < previous ? k_t / previous : 1.0;
      fx_t *= soften;
      fy_t *= soften;
      fz_t *= soften;
      stiffness[m] = k_t;
      const double spring = k_t * k.dt;
      fx_t -= spring * tx;
      fy_t -= spring * ty;
      fz_t -= spring * tz;
      const double cap = k.friction * f_hertz;
      const double f_t2 = fx_t * fx_t + fy_t * fy_t + fz_t * fz_t;
      const double slide = f_t2 > cap * cap ? cap / std::sqrt(f_t2) : 1.0;
      fx_t *= slide;
      fy_t *= slide;
      fz_t *= slide;
      ftx[m] = fx_t;
      fty[m] = fy_t;
      ftz[m] = fz_t;

      fx[m] = f_normal * nx + fx_t;
      fy[m] = f_normal * ny + fy_t;
      fz[m] = f_normal * nz + fz_t;
      lx[m] = ny * fz_t - nz * fy_t;
      ly[m] = nz * fx_t - nx * fz_t;
      lz[m] = nx * fy_t - ny * fx_t;
      overlap[m] = depth;
    }
  }
};

}  // namespace meniscus::dem
