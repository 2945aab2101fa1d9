#pragma once
// Grain state, stored as structure of arrays for the pair loop.
#include <cstdint>
#include <vector>

#include "meniscus/dem/types.hpp"

namespace meniscus::dem {

struct Particles {
  std::vector<Vec3> position;          // in the cell, wrapped into [0, L) [m]
  std::vector<Vec3> velocity;          // fluctuation about the affine field G r [m/s]
  std::vector<Vec3> angular_velocity;  // [rad/s]
  std::vector<Vec3> force;             // [N]
  std::vector<Vec3> torque;            // [N m]
  std::vector<double> radius;          // [m]
  std::vector<double> mass;            // [kg]
  std::vector<std::uint32_t> id;       // original index (grains are reordered for locality)

  std::size_t size() const { return position.size(); }
  double inverse_mass(std::size_t i) const { return 1.0 / mass[i]; }
  // Solid sphere: I = 2/5 m R^2.
  double inverse_inertia(std::size_t i) const { return 2.5 / (mass[i] * radius[i] * radius[i]); }

  void resize(std::size_t n) {
    position.resize(n);
    velocity.assign(n, Vec3::Zero());
    angular_velocity.assign(n, Vec3::Zero());
    force.assign(n, Vec3::Zero());
    torque.assign(n, Vec3::Zero());
    radius.resize(n);
    mass.resize(n);
    id.resize(n);
  }
};

}  // namespace meniscus::dem
