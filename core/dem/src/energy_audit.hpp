#pragma once
// The energy balance of the hard cases' checks: what the grains and contacts store (stored_energy)
// and, with the audit compiled in, what the deforming cell did on them and what the contacts
// dissipated over the sheared phase (EnergyAudit).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <tuple>
#include <vector>

#include "meniscus/dem/engine.hpp"
#include "meniscus/dem/neighbor_list.hpp"
#include "pair_force.hpp"

namespace meniscus::dem {

class EnergyAudit {
 public:
  // The start of a step: its stress so far is the previous step's.
  void open_step(const Tensor3& stress) { stress_before_ = stress; }

  // The step just made in the moved `box` from `during` (the box at the step's start):
  // -V sigma : G dt, trapezoidal in the stress; G_xy = gamma_dot, G_aa = dilation rates.
  void book_step(const ShearBox& during, const ShearBox& box, const Tensor3& stress,
                 double dissipated_j, double dt) {
    auto power = [&](const Tensor3& s) {
      return -box.volume() * (s(0, 1) * during.shear_rate + s(0, 0) * during.strain_rate.x() +
                              s(1, 1) * during.strain_rate.y() + s(2, 2) * during.strain_rate.z());
    };
    boundary_work_j_ += 0.5 * (power(stress_before_) + power(stress)) * dt;
    dissipated_j_ += dissipated_j;
  }

  double boundary_work_j() const { return boundary_work_j_; }
  double dissipated_j() const { return dissipated_j_; }

  // The audit's part of a checkpoint, in file order.
  template <class Self>
  static auto checkpoint_fields(Self& self) {
    return std::tie(self.boundary_work_j_, self.dissipated_j_);
  }

 private:
  Tensor3 stress_before_;       // the stress of the previous step
  double boundary_work_j_ = 0;  // summed over the sheared phase
  double dissipated_j_ = 0;
};

// The energies the grains and their contacts store now, with the audit's sums.
template <EffectSet E>
EnergyReport stored_energy(const Particles& grains, const ShearBox& box, const PairList& list,
                           const std::vector<PairHistory<E>>& history,
                           const PairConstants& constants, const EnergyAudit& audit) {
  EnergyReport e;
  const std::size_t n = grains.size();
  for (std::size_t i = 0; i < n; ++i) {
    e.kinetic_j += 0.5 * grains.mass[i] * grains.velocity[i].squaredNorm() +
                   0.5 / grains.inverse_inertia(i) * grains.angular_velocity[i].squaredNorm();
  }
  const double e_star = constants.effective_modulus;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::uint32_t k = list.row_start[i]; k < list.row_start[i + 1]; ++k) {
      const std::uint32_t j = list.neighbor[k];
      const Vec3 d = box.minimum_image(grains.position[i] - grains.position[j]);
      const double contact = grains.radius[i] + grains.radius[j];
      const double r_star = grains.radius[i] * grains.radius[j] / contact;
      const double gap = d.norm() - contact;
      if (gap < 0) {
        e.elastic_normal_j += 8.0 / 15.0 * e_star * std::sqrt(r_star) * std::pow(-gap, 2.5);
      }
      const PairHistory<E>& h = history[k];
      if (h.tangential_stiffness > 0)
        e.elastic_tangential_j += h.tangential_force.squaredNorm() / (2 * h.tangential_stiffness);
      for_each_effect_of<E>([&]<class Fx>() {
        if constexpr (requires { &Fx::template add_stored_energy<PairConstants, EnergyReport>; })
          Fx::add_stored_energy(constants, h.template of<Fx>(), r_star, gap, e);
      });
    }
  }
  e.audited = E.energy_audit;
  e.boundary_work_j = audit.boundary_work_j();
  e.dissipated_j = audit.dissipated_j();
  return e;
}

}  // namespace meniscus::dem
