#pragma once
// Grain state, stored as structure of arrays for the pair loop.
#include <cstdint>
#include <type_traits>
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

  // n grains, every value zero, for the caller to fill.
  void resize(std::size_t n);
};

// Every per-grain array, in checkpoint order: resizing, reordering for locality, saving and
// loading all visit this one list, so that no array is left out of one of them.
template <class Grains, class Visit>
requires std::is_same_v<std::remove_const_t<Grains>, Particles>
void for_each_grain_array(Grains& grains, Visit&& visit) {
  visit(grains.position);
  visit(grains.velocity);
  visit(grains.angular_velocity);
  visit(grains.force);
  visit(grains.torque);
  visit(grains.radius);
  visit(grains.mass);
  visit(grains.id);
}

inline void Particles::resize(std::size_t n) {
  for_each_grain_array(*this, [n](auto& values) {
    using Value = typename std::remove_reference_t<decltype(values)>::value_type;
    if constexpr (std::is_arithmetic_v<Value>)
      values.assign(n, Value{0});
    else
      values.assign(n, Value::Zero());
  });
}

}  // namespace meniscus::dem
