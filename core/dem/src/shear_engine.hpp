#pragma once
// The engine, instantiated once per supported effect combination (engine_table.cpp), composed of
// one part per job: the integrator (integrator.hpp), the neighbour list's upkeep
// (list_upkeep.hpp), the pair sweep that assembles the forces (pair_sweep.hpp), the team
// schedule of several threads (team_schedule.hpp), the stress sampler (stress_sampler.hpp), the
// cell controller (cell_controller.hpp), the energy audit (energy_audit.hpp) and the checkpoint
// (checkpoint.hpp). Its step functions read as the step's outline.
// Threads: one parallel region per run of steps (advance_in_team), each thread owning one range
// of grains and their rows in every phase.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <string>
#include <tuple>
#include <vector>

#include "cell_controller.hpp"
#include "checkpoint.hpp"
#include "energy_audit.hpp"
#include "integrator.hpp"
#include "list_upkeep.hpp"
#include "measurement.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/dem/engine.hpp"
#include "pair_sweep.hpp"
#include "stress_sampler.hpp"
#include "team_schedule.hpp"

namespace meniscus::dem {

CellController make_cell_controller(const EngineParams& params);
double interaction_range(const EngineParams& params);
std::vector<std::string> names_of(EffectSet effects);

template <EffectSet E>
class ShearEngine final : public Engine {
 public:
  ShearEngine(const EngineParams& params, Particles grains, ShearBox box)
      : params_(params),
        controller_(make_cell_controller(params)),
        grains_(std::move(grains)),
        box_(box),
        threads_(std::max(1, params.integration.threads)),
        dt_(params.integration.timestep_s),
        mean_diameter_(params.grains.diameter_m),
        integrator_(params),
        upkeep_(params, interaction_range(params)),
        sweep_(params, grains_, box_, upkeep_),
        team_(threads_, grains_, sweep_, upkeep_) {
    derive_from_grains();
    upkeep_.size_for(grains_.size());
    stress_.size_for(grains_.size());
    for (auto& r : grains_.position) box_.wrap(r);
    rebuild();
    initial_forces();
    stress_.start(grains_, box_.volume());
  }

  void advance(std::uint64_t steps) override {
    if (threads_ == 1) {
      for (std::uint64_t s = 0; s < steps; ++s) step_on_one_thread();
    } else {
      advance_in_team(steps);
    }
    check_finite();
  }

  void set_phase(Phase phase) override {
    if (phase != phase_) box_.strain_rate.setZero();  // the wall starts at rest in each phase
    phase_ = phase;
  }
  Phase phase() const override { return phase_; }
  void set_shear_rate(double rate) override { shear_rate_ = rate; }

  Measurement measure() const override {
    return measure_state<E>(grains_, box_, upkeep_.list(), upkeep_.history(), stress_,
                            grain_volume_, mean_diameter_);
  }
  EnergyReport energy() const override {
    return stored_energy<E>(grains_, box_, upkeep_.list(), upkeep_.history(), sweep_.constants(),
                            audit_);
  }
  std::vector<LiquidBridge> liquid_bridges() const override {
    return bridges_of<E>(grains_, box_, upkeep_.list(), upkeep_.history());
  }
  void reset_averages() override { stress_.reset_averages(); }

  const Clock& clock() const override { return clock_; }
  const ShearBox& box() const override { return box_; }
  const Particles& particles() const override { return grains_; }
  const EngineParams& params() const override { return params_; }
  EffectSet effects() const override { return E; }
  std::vector<std::string> effect_names() const override { return names_of(E); }
  double interaction_range_m() const override { return interaction_range(params_); }

  std::string save() const override {
    return write_checkpoint<E>([this](auto&& put) { for_each_checkpoint_field(*this, put); });
  }
  void load(const std::string& bytes) override;

 private:
  // One step on one thread: Newton's third law applied at once in the pair loop.
  void step_on_one_thread() {
    open_step();
    for (std::size_t c = 0; c < chunk_count(grains_.size()); ++c) drift_chunk(c);
    const DriftStats stats = upkeep_.drift_stats(box_, dt_);
    upkeep_.commit(stats);
    if (upkeep_.rebuild_due(stats)) rebuild();
    sweep_.direct_forces(true, close_chunk());
    close_step();
  }

  // Steps on a team of threads inside one parallel region (a fork and join costs several
  // barriers on this kind of machine): the drift, the pair loop and the gather each end on a
  // barrier, the serial end of a step runs on one thread. The team leaves the region only when
  // the list must be rebuilt (rebuild() runs its own parallel loops) or at the end.
  void advance_in_team(std::uint64_t steps);

  // The serial start of a step: the box moved by one step, the stress so far the previous one's.
  void open_step() {
    integrator_.open_step(box_, phase_, shear_rate_);
    audit_.open_step(stress_.step_stress());
  }
  void drift_chunk(std::size_t c) { integrator_.drift_chunk(c, grains_, box_, upkeep_.drift()); }
  // The closing half kick of a chunk, once its forces are known, with its kinetic stress.
  auto close_chunk() {
    return [this](std::size_t c) {
      integrator_.close_chunk(c, grains_, box_, stress_.kinetic_of_chunk(c));
    };
  }

  // The serial end of a step: the step's stress, the cell's answer to it, the overlap guard, the
  // energy audit, the clock.
  void close_step() {
    stress_.reduce(sweep_.tallies());
    stress_.add_kinetic(box_.volume());
    stress_.accumulate();
    box_.strain_rate = controller_.rates(phase_, box_.strain_rate, stress_.step_stress(),
                                         grain_volume_ / box_.volume(), box_.length, dt_);
    stress_.check_overlaps(phase_, clock_.step, mean_diameter_);
    if constexpr (E.energy_audit) {
      if (phase_ == Phase::kShear)
        audit_.book_step(integrator_.box_before(), box_, stress_.step_stress(),
                         stress_.step_dissipated_j(), dt_);
    }
    clock_.step += 1;
    clock_.time_s += dt_;
    clock_.strain += box_.shear_rate * dt_;
  }

  // The list rebuilt with the grains reordered: their cached inverses and the team's split of
  // the pairs follow.
  void rebuild() {
    upkeep_.rebuild(grains_, box_);
    integrator_.cache_inverses(grains_);
    team_.after_list_changed();
  }

  // Forces and torques of the current positions (the constructor's; the steps make theirs).
  void initial_forces() {
    if (threads_ == 1) {
      sweep_.direct_forces(false, close_chunk());
    } else {
#pragma omp parallel num_threads(threads_)
      team_.forces_on_team(static_cast<std::size_t>(omp_get_thread_num()),
                           static_cast<std::size_t>(omp_get_num_threads()), false, close_chunk());
    }
    stress_.reduce(sweep_.tallies());
  }

  // Quantities that follow from the grains' sizes (recomputed when a checkpoint is loaded).
  void derive_from_grains() {
    // Summed in the grains' original order (id), which reordering does not change, so that an
    // engine loaded from a checkpoint gets the very same bits.
    std::vector<double> volume_by_id(grains_.size(), 0.0);
    double r_max = 0;
    for (std::size_t i = 0; i < grains_.size(); ++i) {
      r_max = std::max(r_max, grains_.radius[i]);
      volume_by_id.at(grains_.id[i]) = 4.0 / 3.0 * kPi * std::pow(grains_.radius[i], 3);
    }
    grain_volume_ = 0;
    for (double v : volume_by_id) grain_volume_ += v;
    upkeep_.set_largest_radius(r_max);
  }

  void check_finite() const;

  // The state a checkpoint holds after its tag and effects, in file order (save and load).
  template <class Self, class Visit>
  static void for_each_checkpoint_field(Self& self, Visit&& visit) {
    visit(self.clock_);
    visit(self.phase_);
    visit(self.shear_rate_);
    visit(self.box_);
    for_each_grain_array(self.grains_, visit);
    ListUpkeep<E>::for_each_checkpoint_field(self.upkeep_, visit);
    visit(self.controller_.approach_done);
    auto visit_each = [&visit](auto fields) {
      std::apply([&visit](auto&... field) { (visit(field), ...); }, fields);
    };
    visit_each(StressSampler::checkpoint_fields(self.stress_));
    visit_each(EnergyAudit::checkpoint_fields(self.audit_));
  }

  EngineParams params_;
  CellController controller_;
  Particles grains_;
  ShearBox box_;
  int threads_;
  double dt_;
  double mean_diameter_;
  double grain_volume_ = 0;
  Phase phase_ = Phase::kPreparation;
  double shear_rate_ = 0;
  Clock clock_;

  GsllodIntegrator integrator_;
  ListUpkeep<E> upkeep_;
  PairSweep<E> sweep_;
  TeamSchedule<E> team_;
  StressSampler stress_;
  EnergyAudit audit_;
};

template <EffectSet E>
void ShearEngine<E>::advance_in_team(std::uint64_t steps) {
  std::uint64_t done = 0;
  std::exception_ptr failure;
  bool drifted = false;  // the step in progress stopped after its drift for a rebuild
  if (steps == 0) return;
  open_step();
  while (true) {
    if (drifted) {
      upkeep_.commit(upkeep_.drift_stats(box_, dt_));
      rebuild();
    }
#pragma omp parallel num_threads(threads_)
    {
      const auto me = static_cast<std::size_t>(omp_get_thread_num());
      const auto team = static_cast<std::size_t>(omp_get_num_threads());
      bool resumed = drifted;  // read by every thread before anyone writes it (after the region)
      while (true) {
        DriftStats stats{};
        if (!resumed) {
          team_.claim_shared(me, grains_.position);  // the closing kicks claimed the velocities
          team_.run_share(me, team, [this](std::size_t c) { drift_chunk(c); });
#pragma omp barrier
          stats = upkeep_.drift_stats(box_, dt_);  // the same shared data: the same decision
          if (upkeep_.rebuild_due(stats)) break;
        }
        team_.forces_on_team(me, team, true, close_chunk());
#pragma omp barrier
        // The serial end always on thread 0, so that its state (the stress sums, the box, the
        // clock, the split's times) stays in one core's cache (`single` lets either thread take
        // it): two threads +1 to +3 % at N = 4000 dry.
        if (me == 0) {
          if (!resumed) upkeep_.commit(stats);
          try {
            close_step();
          } catch (...) {
            failure = std::current_exception();
          }
          team_.after_step(clock_.step);
          ++done;
          if (!failure && done < steps) open_step();
        }
#pragma omp barrier
        if (failure || done == steps) break;
        resumed = false;
      }
    }
    if (failure) std::rethrow_exception(failure);
    if (done == steps) return;
    drifted = true;  // the region ended for a rebuild
  }
}

template <EffectSet E>
void ShearEngine<E>::check_finite() const {
  for (std::size_t i = 0; i < grains_.size(); ++i) {
    if (!grains_.position[i].allFinite() || !grains_.velocity[i].allFinite() ||
        !grains_.angular_velocity[i].allFinite()) {
      throw NumericalError("grain " + std::to_string(grains_.id[i]) +
                           " has a non-finite position or velocity at step " +
                           std::to_string(clock_.step));
    }
  }
  for (double s : stress_.step_stress().c) {
    if (!std::isfinite(s))
      throw NumericalError("the stress is not finite at step " + std::to_string(clock_.step));
  }
  if (!std::isfinite(box_.length.y()) || box_.length.y() <= 0)
    throw NumericalError("the cell height diverged at step " + std::to_string(clock_.step));
}

template <EffectSet E>
void ShearEngine<E>::load(const std::string& bytes) {
  read_checkpoint<E>(bytes, [this](auto&& get) { for_each_checkpoint_field(*this, get); });
  if (grains_.size() != params_.grains.count || upkeep_.list().grains() != grains_.size())
    throw InputError("checkpoint", "the checkpoint does not match the scene (grain count)");
  derive_from_grains();
  integrator_.cache_inverses(grains_);
  stress_.forget_overlaps();
  upkeep_.size_for(grains_.size());
  sweep_.size_sums();
  team_.after_list_changed();
}

}  // namespace meniscus::dem
