#pragma once
// The measurements of the state (physics.md section 5): the averaged stress and what the
// contacts, bridges and grains look like after the last step.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "meniscus/dem/engine.hpp"
#include "meniscus/dem/neighbor_list.hpp"
#include "pair_state.hpp"
#include "stress_sampler.hpp"

namespace meniscus::dem {

template <EffectSet E>
Measurement measure_state(const Particles& grains, const ShearBox& box, const PairList& list,
                          const std::vector<PairHistory<E>>& history, const StressSampler& stress,
                          double grain_volume, double mean_diameter) {
  Measurement m;
  const std::size_t n = grains.size();
  m.stress_pa = stress.averaged_stress();
  m.mu_eff = m.stress_pa(1, 1) != 0 ? -m.stress_pa(0, 1) / m.stress_pa(1, 1) : 0;
  m.solid_fraction = grain_volume / box.volume();
  m.cell_length_m = box.length;
  m.steps_averaged = stress.steps_averaged();
  m.max_overlap_over_d = stress.max_overlap() / mean_diameter;
  m.pairs_per_grain = static_cast<double>(list.pairs()) / n;

  std::vector<std::uint32_t> contacts(n, 0);
  std::size_t total = 0, bridges = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::uint32_t k = list.row_start[i]; k < list.row_start[i + 1]; ++k) {
      const std::uint32_t j = list.neighbor[k];
      const Vec3 d = box.minimum_image(grains.position[i] - grains.position[j]);
      const double contact = grains.radius[i] + grains.radius[j];
      if (d.squaredNorm() < contact * contact) {
        ++contacts[i];
        ++contacts[j];
        ++total;
      }
      if constexpr (E.template has<Capillary>())
        bridges += history[k].template of<Capillary>().bonded ? 1 : 0;
    }
  }
  m.coordination = 2.0 * total / n;
  // Rattlers: grains with fewer than 2 contacts carry no force chain.
  std::size_t kept = 0, kept_contacts = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (contacts[i] >= 2) {
      ++kept;
      kept_contacts += contacts[i];
    }
  }
  m.coordination_non_rattlers = kept ? static_cast<double>(kept_contacts) / kept : 0;
  m.bridges_per_grain = 2.0 * bridges / n;
  double kinetic = 0;
  for (std::size_t i = 0; i < n; ++i) {
    kinetic += 0.5 * grains.mass[i] * grains.velocity[i].squaredNorm() +
               0.5 / grains.inverse_inertia(i) * grains.angular_velocity[i].squaredNorm();
  }
  m.kinetic_energy_j = kinetic;
  return m;
}

template <EffectSet E>
std::vector<LiquidBridge> bridges_of(const Particles& grains, const ShearBox& box,
                                     const PairList& list,
                                     const std::vector<PairHistory<E>>& history) {
  std::vector<LiquidBridge> bridges;
  if constexpr (E.template has<Capillary>()) {
    for (std::size_t i = 0; i < grains.size(); ++i) {
      for (std::uint32_t k = list.row_start[i]; k < list.row_start[i + 1]; ++k) {
        if (!history[k].template of<Capillary>().bonded) continue;
        const std::uint32_t j = list.neighbor[k];
        const Vec3 d = box.minimum_image(grains.position[j] - grains.position[i]);
        const double distance = d.norm();
        bridges.push_back({static_cast<std::uint32_t>(i), j, d / distance,
                           distance - grains.radius[i] - grains.radius[j]});
      }
    }
  }
  return bridges;
}

}  // namespace meniscus::dem
