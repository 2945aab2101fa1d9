#pragma once
// The triply periodic cell with Lees-Edwards images in y, as a small value type that knows its
// shear. x = flow, y = gradient, z = vorticity. The image of a point across the top (y + L_y) is
// shifted by +shear_offset in x. The cell deforms affinely with the velocity gradient
//   G = shear_rate e_x (x) e_y + diag(strain_rate),
// so a grain's velocity is u + G r, with u its fluctuation (what the integrator carries).
#include <cmath>

#include "meniscus/dem/types.hpp"

namespace meniscus::dem {

struct ShearBox {
  Vec3 length{1, 1, 1};      // L_x, L_y, L_z [m]
  double shear_offset = 0;   // x shift of the image across the top [m], kept in [0, L_x)
  double shear_rate = 0;     // gamma_dot [1/s]
  Vec3 strain_rate{0, 0, 0};  // dilation rates dL/dt / L along x, y, z [1/s]

  double volume() const { return length.x() * length.y() * length.z(); }

  // Affine velocity of the point r: G r.
  Vec3 affine_velocity(const Vec3& r) const {
    return {shear_rate * r.y() + strain_rate.x() * r.x(), strain_rate.y() * r.y(),
            strain_rate.z() * r.z()};
  }

  // G applied to a fluctuation: the g-SLLOD term that keeps d(u + G r)/dt = F/m.
  Vec3 gradient_times(const Vec3& u) const { return affine_velocity(u); }

  // Nearest image of a separation vector; exact when every length exceeds twice the range.
  Vec3 minimum_image(Vec3 d) const {
    const double ly = length.y();
    if (d.y() > 0.5 * ly) {
      d.y() -= ly;
      d.x() -= shear_offset;
    } else if (d.y() < -0.5 * ly) {
      d.y() += ly;
      d.x() += shear_offset;
    }
    // Separations of wrapped positions lie within one period (two in x after the y shift).
    const double lx = length.x(), lz = length.z();
    while (d.x() > 0.5 * lx) d.x() -= lx;
    while (d.x() < -0.5 * lx) d.x() += lx;
    if (d.z() > 0.5 * lz) {
      d.z() -= lz;
    } else if (d.z() < -0.5 * lz) {
      d.z() += lz;
    }
    return d;
  }

  // Brings a position back into [0, L) in every direction (y first: it shifts x).
  void wrap(Vec3& r) const {
    const double ly = length.y();
    if (r.y() >= ly || r.y() < 0) {
      const double k = std::floor(r.y() / ly);
      r.y() -= k * ly;
      r.x() -= k * shear_offset;
      if (r.y() >= ly) r.y() -= ly;  // guard against round-off at the edge
    }
    r.x() -= length.x() * std::floor(r.x() / length.x());
    r.z() -= length.z() * std::floor(r.z() / length.z());
    if (r.x() >= length.x()) r.x() -= length.x();
    if (r.z() >= length.z()) r.z() -= length.z();
  }

  // Advances the cell by dt with the current rates; grains follow through affine_velocity.
  void advance(double dt) {
    shear_offset += shear_rate * length.y() * dt;
    for (int a = 0; a < 3; ++a) length[a] *= 1.0 + strain_rate[a] * dt;
    shear_offset *= 1.0 + strain_rate.x() * dt;
    shear_offset -= length.x() * std::floor(shear_offset / length.x());
  }
};

}  // namespace meniscus::dem
