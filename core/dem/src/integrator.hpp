#pragma once
// Velocity Verlet on the velocity fluctuations u with the g-SLLOD term (du/dt = F/m - G u, so
// that the full velocity u + G r obeys Newton), forces evaluated with the half-step velocities.
// A step opens with the box moved by one step (open_step); each chunk of grains then gets its
// opening half kick and drift (drift_chunk) and, once its forces are known, its closing half
// kick (close_chunk).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "chunks.hpp"
#include "meniscus/dem/engine.hpp"
#include "meniscus/dem/particles.hpp"
#include "meniscus/dem/shear_box.hpp"

namespace meniscus::dem {

// What the drift leaves for the neighbour list's margin (list_upkeep.hpp).
struct DriftRecord {
  std::vector<Vec3> displacement;    // fluctuation displacement since the last list build
  std::vector<double> chunk_max_d2;  // per chunk: the largest squared displacement
};

class GsllodIntegrator {
 public:
  explicit GsllodIntegrator(const EngineParams& params)
      : dt_(params.integration.timestep_s),
        prep_damping_rate_(1.0 / (params.grains.diameter_m *
                                  std::sqrt(params.grains.density_kg_m3 /
                                            std::max(params.shear.normal_stress_pa, 1e-300)))),
        prep_max_step_(1e-3 * params.grains.diameter_m) {}

  double dt() const { return dt_; }
  // The box at the start of the step in progress.
  const ShearBox& box_before() const { return box_before_; }

  // The serial start of a step: the wall's rate, then the box moved by one step. The box before
  // the move gives the opening kick's gradient, the drift's affine field and the audit's G.
  void open_step(ShearBox& box, Phase phase, double shear_rate) {
    box.shear_rate = phase == Phase::kShear ? shear_rate : 0.0;
    box_before_ = box;
    kick_ = kick_terms(phase);
    box.advance(dt_);
  }

  // 1/m and 1/I per grain, in the current grain order: the kicks would divide twice per grain.
  void cache_inverses(const Particles& grains) {
    const std::size_t n = grains.size();
    inverse_mass_.resize(n);
    inverse_inertia_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      inverse_mass_[i] = grains.inverse_mass(i);
      inverse_inertia_[i] = grains.inverse_inertia(i);
    }
  }

  // The opening half kick and the drift of one chunk of grains (each grain's drift needs only its
  // own kick): r += (u + G r) dt, then wrapped into the moved cell `box`.
  void drift_chunk(std::size_t c, Particles& grains, const ShearBox& box, DriftRecord& drift) {
    const KickTerms k = kick_;  // local copies, as in close_chunk
    const ShearBox before = box_before_, after = box;
    const std::size_t end = chunk_end(c, grains.size());
    double chunk_max = 0;
    for (std::size_t i = c * kChunk; i < end; ++i) {
      half_kick(i, k, before, grains);
      Vec3& r = grains.position[i];
      const Vec3 du = grains.velocity[i] * dt_;
      r += du + before.affine_velocity(r) * dt_;
      after.wrap(r);
      drift.displacement[i] += du;
      chunk_max = std::max(chunk_max, drift.displacement[i].squaredNorm());
    }
    drift.chunk_max_d2[c] = chunk_max;
  }

  // The closing half kick of one chunk of grains, after their forces are known; it also sums the
  // chunk's kinetic stress (sum m u (x) u) into `kinetic`.
  void close_chunk(std::size_t c, Particles& grains, const ShearBox& moved, Tensor3& kinetic) {
    // Local copies: the grains' stores could alias the members, which would be reloaded per grain.
    const KickTerms k = kick_;
    const ShearBox box = moved;
    const std::size_t end = chunk_end(c, grains.size());
    Tensor3 sum;
    for (std::size_t i = c * kChunk; i < end; ++i) {
      half_kick(i, k, box, grains);
      const Vec3& u = grains.velocity[i];
      sum.add_outer(grains.mass[i] * u, u);
    }
    kinetic = sum;
  }

 private:
  struct KickTerms {
    double half_step;  // dt / 2
    double damping;    // preparation damping rate [1/s] (0 in the sheared phase)
    bool preparation;
  };
  KickTerms kick_terms(Phase phase) const {
    const bool prep = phase == Phase::kPreparation;
    return {0.5 * dt_, prep ? prep_damping_rate_ : 0.0, prep};
  }

  // Half a kick of grain i: u += dt/2 (F/m - G u [- preparation damping]), w += dt/2 T/I.
  void half_kick(std::size_t i, const KickTerms& k, const ShearBox& box, Particles& grains) {
    Vec3& u = grains.velocity[i];
    const Vec3 accel = grains.force[i] * inverse_mass_[i] - box.gradient_times(u) - k.damping * u;
    u += k.half_step * accel;
    Vec3& w = grains.angular_velocity[i];
    w += k.half_step * (grains.torque[i] * inverse_inertia_[i] - k.damping * w);
    if (k.preparation) {
      // A start denser than jamming must not explode: cap the fluctuation step.
      const double step = u.norm() * dt_;
      if (step > prep_max_step_) u *= prep_max_step_ / step;
    }
  }

  double dt_;
  double prep_damping_rate_;
  double prep_max_step_;
  ShearBox box_before_;  // the box at the start of the step in progress (open_step)
  KickTerms kick_{};     // this step's half kicks
  std::vector<double> inverse_mass_, inverse_inertia_;  // cache_inverses()
};

}  // namespace meniscus::dem
