#pragma once
// The engine, instantiated once per supported effect combination (engine_table.cpp).
// Integrator: velocity Verlet on the fluctuations u with the g-SLLOD term (du/dt = F/m - G u, so
// that the full velocity u + G r obeys Newton), forces evaluated with the half-step velocity.
// Forces: pair loop over the half Verlet list; on one thread Newton's third law at once. On
// several threads the plain dry law does the same for each thread's own grains, and evaluates a
// second time the pairs of other threads' rows that reach them (own_forces); the effects write
// one slot per pair, then gather per grain in list order. Either way every grain's force is
// summed in pair order: the same bits for any thread count. The plain dry law goes through
// ContactBatch.
// Threads: one parallel region per run of steps (advance_in_team), each thread owning one range
// of grains and their rows in every phase (work_split.hpp).
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <sstream>
#include <string>
#include <vector>

#include "cell_controller.hpp"
#include "contact_batch.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/dem/binary_io.hpp"
#include "meniscus/dem/engine.hpp"
#include "meniscus/dem/neighbor_list.hpp"
#include "pair_force.hpp"
#include "work_split.hpp"

namespace meniscus::dem {

PairConstants make_pair_constants(const EngineParams& params);
CellController make_cell_controller(const EngineParams& params);
double interaction_range(const EngineParams& params);
std::vector<std::string> names_of(EffectSet effects);

template <EffectSet E>
class ShearEngine final : public Engine {
 public:
  ShearEngine(const EngineParams& params, Particles grains, ShearBox box)
      : params_(params),
        constants_(make_pair_constants(params)),
        controller_(make_cell_controller(params)),
        grains_(std::move(grains)),
        box_(box),
        threads_(std::max(1, params.integration.threads)),
        dt_(params.integration.timestep_s) {
    constants_.dt = dt_;
    derive_from_grains();
    mean_diameter_ = params.grains.diameter_m;
    prep_damping_rate_ =
        1.0 /
        (params.grains.diameter_m *
         std::sqrt(params.grains.density_kg_m3 / std::max(params.shear.normal_stress_pa, 1e-300)));
    prep_max_step_ = 1e-3 * mean_diameter_;
    displacement_.assign(grains_.size(), Vec3::Zero());
    lever_.assign(grains_.size(), Vec3::Zero());
    if constexpr (E.rolling_resistance) rolling_.assign(grains_.size(), Vec3::Zero());
    for (auto& r : grains_.position) box_.wrap(r);
    size_chunk_arrays();
    rebuild();
    initial_forces();
    overlap_too_large_ = false;  // a loose or dense start may overlap; only the shear is checked
    // The stress of the initial state, so that a measurement before the first step is in Pa.
    Tensor3 kinetic;
    for (std::size_t i = 0; i < grains_.size(); ++i)
      kinetic.add_outer(grains_.mass[i] * grains_.velocity[i], grains_.velocity[i]);
    step_stress_ += kinetic;
    step_stress_ = step_stress_ * (1.0 / box_.volume());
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

  Measurement measure() const override;
  EnergyReport energy() const override;
  void reset_averages() override {
    stress_sum_ = Tensor3{};
    steps_averaged_ = 0;
    max_overlap_ = 0;
  }

  const Clock& clock() const override { return clock_; }
  const ShearBox& box() const override { return box_; }
  const Particles& particles() const override { return grains_; }
  const EngineParams& params() const override { return params_; }
  EffectSet effects() const override { return E; }
  std::vector<std::string> effect_names() const override { return names_of(E); }
  double interaction_range_m() const override { return interaction_range(params_); }

  std::string save() const override;
  void load(const std::string& bytes) override;

 private:
  // The state a checkpoint holds after its tag and effects, in file order (save and load).
  template <class Self, class Visit>
  static void for_each_checkpoint_field(Self& self, Visit&& visit);

  static constexpr std::size_t kChunk = 32;  // rows per reduction chunk (fixed: determinism)
  static constexpr std::uint64_t kRebalanceSteps = 32;  // see advance_in_team

  // One step on one thread: Newton's third law applied at once in the pair loop.
  void step_on_one_thread() {
    open_step();
    for (std::size_t c = 0; c < chunk_count(); ++c) drift_chunk(c);
    const DriftStats stats = drift_stats();
    commit(stats);
    if (rebuild_due(stats)) rebuild();
    direct_forces(true);
    close_step();
  }

  // Steps on a team of threads inside one parallel region (a fork and join costs several
  // barriers on this kind of machine): the drift, the pair loop and the gather each end on a
  // barrier, the serial end of a step runs on one thread. The team leaves the region only when
  // the list must be rebuilt (rebuild() runs its own parallel loops) or at the end.
  void advance_in_team(std::uint64_t steps) {
    std::uint64_t done = 0;
    std::exception_ptr failure;
    bool drifted = false;  // the step in progress stopped after its drift for a rebuild
    if (steps == 0) return;
    open_step();
    while (true) {
      if (drifted) {
        commit(drift_stats());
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
            run_share(split_, me, team, [this](std::size_t c) { drift_chunk(c); });
#pragma omp barrier
            stats = drift_stats();  // the same shared data for every thread: the same decision
            if (rebuild_due(stats)) break;
          }
          forces_on_team(me, team, true);
#pragma omp barrier
#pragma omp single
          {
            if (!resumed) commit(stats);
            try {
              close_step();
            } catch (...) {
              failure = std::current_exception();
            }
            if constexpr (kBatched) {
              // A moved bound changes the foreign pairs (a scan of the list): the dry team
              // rebalances on the times of kRebalanceSteps steps at once.
              if (clock_.step % kRebalanceSteps == 0 && split_.rebalance()) find_foreign_pairs();
            } else {
              split_.rebalance();
            }
            ++done;
            if (!failure && done < steps) open_step();
          }
          if (failure || done == steps) break;
          resumed = false;
        }
      }
      if (failure) std::rethrow_exception(failure);
      if (done == steps) return;
      drifted = true;  // the region ended for a rebuild
    }
  }

  struct KickTerms {
    double half_step;  // dt / 2
    double damping;    // preparation damping rate [1/s] (0 in the sheared phase)
    bool preparation;
  };
  KickTerms kick_terms() const {
    const bool prep = phase_ == Phase::kPreparation;
    return {0.5 * dt_, prep ? prep_damping_rate_ : 0.0, prep};
  }

  std::size_t chunk_count() const {
    return (grains_.size() + kChunk - 1) / kChunk;
  }
  void size_chunk_arrays() {
    chunk_max_d2_.assign(chunk_count(), 0.0);
    tallies_.assign(chunk_count(), PairTally{});
    kinetic_.assign(chunk_count(), Tensor3{});
  }

  // The serial start of a step: the wall's rate, then the box moved by one step. The box before
  // the move gives the opening kick's gradient, the drift's affine field and the audit's G.
  void open_step() {
    box_.shear_rate = phase_ == Phase::kShear ? shear_rate_ : 0.0;
    box_before_ = box_;
    stress_before_ = step_stress_;
    kick_ = kick_terms();
    box_.advance(dt_);
  }

  // Half a kick of grain i: u += dt/2 (F/m - G u [- preparation damping]), w += dt/2 T/I.
  void half_kick(std::size_t i, const KickTerms& k, const ShearBox& box) {
    Vec3& u = grains_.velocity[i];
    const Vec3 accel = grains_.force[i] * inverse_mass_[i] - box.gradient_times(u) - k.damping * u;
    u += k.half_step * accel;
    Vec3& w = grains_.angular_velocity[i];
    w += k.half_step * (grains_.torque[i] * inverse_inertia_[i] - k.damping * w);
    if (k.preparation) {
      // A start denser than jamming must not explode: cap the fluctuation step.
      const double step = u.norm() * dt_;
      if (step > prep_max_step_) u *= prep_max_step_ / step;
    }
  }

  // The closing half kick of one chunk of grains, after their forces are known; it also sums the
  // chunk's kinetic stress.
  void close_chunk(std::size_t c) {
    // Local copies: the grains' stores could alias the members, which would be reloaded per grain.
    const KickTerms k = kick_;
    const ShearBox box = box_;
    const std::size_t end = std::min(grains_.size(), (c + 1) * kChunk);
    Tensor3 kinetic;
    for (std::size_t i = c * kChunk; i < end; ++i) {
      half_kick(i, k, box);
      const Vec3& u = grains_.velocity[i];
      kinetic.add_outer(grains_.mass[i] * u, u);
    }
    kinetic_[c] = kinetic;
  }

  // The opening half kick and the drift of one chunk of grains (each grain's drift needs only its
  // own kick): r += (u + G r) dt, then wrapped into the moved cell.
  void drift_chunk(std::size_t c) {
    const KickTerms k = kick_;  // local copies, as in close_chunk
    const ShearBox before = box_before_, after = box_;
    const std::size_t end = std::min(grains_.size(), (c + 1) * kChunk);
    double chunk_max = 0;
    for (std::size_t i = c * kChunk; i < end; ++i) {
      half_kick(i, k, before);
      Vec3& r = grains_.position[i];
      const Vec3 du = grains_.velocity[i] * dt_;
      r += du + before.affine_velocity(r) * dt_;
      after.wrap(r);
      displacement_[i] += du;
      chunk_max = std::max(chunk_max, displacement_[i].squaredNorm());
    }
    chunk_max_d2_[c] = chunk_max;
  }

  // What the drift did to the list's margin, read without writing (every thread of a team asks).
  struct DriftStats {
    double max_displacement = 0;    // largest fluctuation displacement since the build [m]
    double affine_since_build = 0;  // accumulated |G| dt since the build
  };
  DriftStats drift_stats() const {
    double max_d2 = 0;
    for (double d2 : chunk_max_d2_) max_d2 = std::max(max_d2, d2);
    return {std::sqrt(max_d2),
            affine_since_build_ +
                (std::abs(box_.shear_rate) + box_.strain_rate.cwiseAbs().maxCoeff()) * dt_};
  }
  void commit(const DriftStats& stats) {
    max_displacement_ = stats.max_displacement;
    affine_since_build_ = stats.affine_since_build;
  }

  // The serial end of a step: the step's stress, the cell control, the energy audit, the clock.
  void close_step() {
    reduce_tallies();
    control();
    if constexpr (E.energy_audit) {
      if (phase_ == Phase::kShear) {
        // -V sigma : G dt, trapezoidal in the stress; G_xy = gamma_dot, G_aa = dilation rates.
        const ShearBox& during = box_before_;
        auto power = [&](const Tensor3& s) {
          return -box_.volume() *
                 (s(0, 1) * during.shear_rate + s(0, 0) * during.strain_rate.x() +
                  s(1, 1) * during.strain_rate.y() + s(2, 2) * during.strain_rate.z());
        };
        boundary_work_j_ += 0.5 * (power(stress_before_) + power(step_stress_)) * dt_;
        dissipated_j_ += step_dissipated_j_;
      }
    }
    clock_.step += 1;
    clock_.time_s += dt_;
    clock_.strain += box_.shear_rate * dt_;
  }

  // A pair's distance changes by at most |D_i| + |D_j| (fluctuations) plus the affine stretch
  // of its separation (< list range): beyond the skin the list may miss a pair.
  bool rebuild_due(const DriftStats& s) const {
    return 2 * s.max_displacement + s.affine_since_build * list_range_ >=
           params_.integration.skin_m;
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
    list_range_ = 2 * r_max + interaction_range(params_) + params_.integration.skin_m;
  }

  // 1/m and 1/I per grain, in the current grain order: the kicks would divide twice per grain.
  void cache_inverses() {
    const std::size_t n = grains_.size();
    inverse_mass_.resize(n);
    inverse_inertia_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      inverse_mass_[i] = grains_.inverse_mass(i);
      inverse_inertia_[i] = grains_.inverse_inertia(i);
    }
  }

  // This thread's parts of `split` (parts me, me + team, ...): fn(chunk) over each, the time
  // added to the part's (the results do not depend on the bounds).
  template <class ChunkFn>
  static void run_share(WorkSplit& split, std::size_t me, std::size_t team, ChunkFn&& fn) {
    for (std::size_t p = me; p < split.parts(); p += team) {
      const auto start = std::chrono::steady_clock::now();
      for (std::size_t c = split.begin(p); c < split.end(p); ++c) fn(c);
      split.record(p,
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
  }

  void rebuild();
  // The threads' split starts from equal pairs, then follows the measured times; the foreign
  // pairs (dry law) or the per-pair outputs (the effects) follow the list.
  void after_list_changed() {
    if (threads_ == 1) return;
    if (split_.parts() == 0)
      split_ = WorkSplit(split_chunks_by_pairs(list_.row_start, kChunk, threads_));
    if constexpr (kBatched) {
      find_foreign_pairs();
    } else {
      output_.assign(list_.pairs(), PairOutput<E>{});
    }
  }
  // Forces and torques of the current positions (the constructor's; the steps make theirs).
  void initial_forces();
  // One thread: the pair loop with Newton's third law at once, then the torques; with `closing`,
  // each chunk's closing half kick follows (the kick of a grain needs only its own force).
  void direct_forces(bool closing);
  // Zeroes the force, lever and rolling sums of grains [first, last).
  void clear_sums(std::size_t first, std::size_t last);
  // The torques of chunks [first_chunk, last_chunk) from their sums, then (closing) their kicks.
  void torques_and_close(std::size_t first_chunk, std::size_t last_chunk, bool closing);
  // Several threads: the forces and torques of one chunk of grains from the pair outputs, in the
  // order the direct loop meets them (the same bits), then the chunk's closing kick.
  void gather_chunk(std::size_t c, bool closing);
  // This thread's share of the forces and torques, with a barrier inside; with `closing`, its
  // grains' closing kicks (called by every thread of a team, inside a parallel region).
  void forces_on_team(std::size_t me, std::size_t team, bool closing) {
    if constexpr (kBatched) {
      own_forces(me);
#pragma omp barrier
      own_close(me, closing);
    } else {
      run_share(split_, me, team, [this](std::size_t c) { evaluate_chunk<false>(c); });
#pragma omp barrier
      run_share(split_, me, team, [this, closing](std::size_t c) { gather_chunk(c, closing); });
    }
  }
  // The dry law on a team: each thread sums the forces on its own grains as one thread does, in
  // pair order, from the pairs of its rows and from the pairs of other threads' rows whose
  // second grain is its own (foreign pairs), which it evaluates too, with its own copy of their
  // springs. No pair output crosses between the cores, and the sums are the one-thread bits.
  // The closing kicks wait for every thread's pairs: a foreign pair reads the other thread's
  // half-step velocities.
  void own_forces(std::size_t me);
  void own_close(std::size_t me, bool closing);
  struct ForeignPair {
    std::uint32_t pair, row;
  };
  // Pairs in other threads' rows whose second grain a thread owns: rows below its range (summed
  // before its own rows) and above it (after), ascending, each with its copy of the spring.
  struct ForeignPairs {
    std::vector<ForeignPair> below, above;
    std::vector<PairHistory<E>> below_history, above_history;
  };
  void find_foreign_pairs();
  void evaluate_foreign(const std::vector<ForeignPair>& pairs,
                        std::vector<PairHistory<E>>& springs);
  template <bool kDirect>
  void evaluate_chunk(std::size_t c) {
    if constexpr (kBatched) {
      batched_chunk<kDirect>(c);
    } else {
      scalar_chunk<kDirect>(c);
    }
  }
  // The pairs of one chunk: the plain dry law evaluates its contacts in batches
  // (contact_batch.hpp), the effects keep the one-pair evaluator.
  static constexpr bool kBatched = E == EffectSet{};
  template <bool kDirect>
  void scalar_chunk(std::size_t c);
  template <bool kDirect>
  void batched_chunk(std::size_t c, std::uint32_t own_begin = 0,
                     std::uint32_t own_end = UINT32_MAX);
  // kDirect: Newton's third law at once, to second grains in [own_begin, own_end) only.
  template <bool kDirect>
  void flush_batch(ContactBatch& batch, PairTally& tally, std::uint32_t own_begin = 0,
                   std::uint32_t own_end = UINT32_MAX);
  void reduce_tallies();
  void control();
  void check_finite() const;

  EngineParams params_;
  PairConstants constants_;
  CellController controller_;
  Particles grains_;
  ShearBox box_;
  int threads_;
  double dt_;
  Phase phase_ = Phase::kPreparation;
  double shear_rate_ = 0;
  Clock clock_;
  ShearBox box_before_;    // the box at the start of the step in progress (open_step)
  Tensor3 stress_before_;  // the stress of the previous step (energy audit)
  KickTerms kick_{};       // this step's half kicks

  double grain_volume_ = 0;
  double mean_diameter_ = 0;
  double list_range_ = 0;
  double prep_damping_rate_ = 0;
  double prep_max_step_ = 0;

  PairList list_;
  std::vector<PairHistory<E>> history_;
  std::vector<PairOutput<E>> output_;  // threads > 1, laws other than the plain dry one
  std::vector<ForeignPairs> foreign_;  // per thread (own_forces)
  // Each thread's chunks of grains (threads > 1), the same in the drift, the pair loop (their
  // rows) and the gather: a thread's rows are its grains, whose cache lines stay in its core.
  WorkSplit split_;
  // Per chunk of grains (size_chunk_arrays): the largest squared displacement since the build,
  // the pair loop's sums, the kinetic stress from the closing kick.
  std::vector<double> chunk_max_d2_;
  std::vector<PairTally> tallies_;
  std::vector<Tensor3> kinetic_;
  std::vector<Vec3> displacement_;  // fluctuation displacement since the last list build
  std::vector<double> inverse_mass_, inverse_inertia_;  // cache_inverses()
  std::vector<Vec3> lever_;    // sum of n x F_t per grain (single-thread loop)
  std::vector<Vec3> rolling_;  // rolling torque per grain (single-thread loop)
  double max_displacement_ = 0;
  double affine_since_build_ = 0;  // accumulated |G| dt since the last build

  Tensor3 step_stress_;  // this step's stress (contact + kinetic) [Pa]
  Tensor3 stress_sum_;
  std::uint64_t steps_averaged_ = 0;
  double max_overlap_ = 0;
  bool overlap_too_large_ = false;
  double step_dissipated_j_ = 0;
  double boundary_work_j_ = 0;  // summed over the sheared phase (energy audit)
  double dissipated_j_ = 0;
};

template <EffectSet E>
void ShearEngine<E>::rebuild() {
  const CellGrid grid = make_cell_grid(box_, list_range_);
  const std::vector<std::uint32_t> order = cell_order(grains_.position, grid);
  auto permute = [&order](auto& v) {
    auto copy = v;
    for (std::size_t i = 0; i < order.size(); ++i) v[i] = copy[order[i]];
  };
  for_each_grain_array(grains_, permute);
  cache_inverses();

  // Each pair at its own range (r_i + r_j + gap range): the cells are sized for the largest.
  PairList next =
      build_pair_list(grains_.position, grains_.radius, box_, grid,
                      interaction_range(params_) + params_.integration.skin_m, threads_);
  std::vector<PairHistory<E>> carried(next.pairs());
  const std::size_t n = grains_.size();
  if (!list_.neighbor.empty()) {
#pragma omp parallel for schedule(static) num_threads(threads_)
    for (std::size_t i = 0; i < n; ++i) {
      for (std::uint32_t k = next.row_start[i]; k < next.row_start[i + 1]; ++k) {
        // The pair (a, b) in the old indices, in a's row or, seen from b, in b's.
        const std::uint32_t a = order[i], b = order[next.neighbor[k]];
        if (const std::int64_t old = list_.find(a, b); old >= 0) {
          carried[k] = history_[old];
        } else if (const std::int64_t flipped = list_.find(b, a); flipped >= 0) {
          carried[k] = history_[flipped];
          carried[k].flip();
        }
      }
    }
  }
  list_ = std::move(next);
  history_ = std::move(carried);
  after_list_changed();
  std::fill(displacement_.begin(), displacement_.end(), Vec3::Zero());
  max_displacement_ = 0;
  affine_since_build_ = 0;
}

template <EffectSet E>
void ShearEngine<E>::initial_forces() {
  if (threads_ == 1) {
    direct_forces(false);
  } else {
#pragma omp parallel num_threads(threads_)
    forces_on_team(static_cast<std::size_t>(omp_get_thread_num()),
                   static_cast<std::size_t>(omp_get_num_threads()), false);
  }
  reduce_tallies();
}

template <EffectSet E>
void ShearEngine<E>::direct_forces(bool closing) {
  clear_sums(0, grains_.size());
  for (std::size_t c = 0; c < chunk_count(); ++c) evaluate_chunk<true>(c);
  torques_and_close(0, chunk_count(), closing);
}

template <EffectSet E>
void ShearEngine<E>::clear_sums(std::size_t first, std::size_t last) {
  std::fill(grains_.force.begin() + first, grains_.force.begin() + last, Vec3::Zero());
  std::fill(lever_.begin() + first, lever_.begin() + last, Vec3::Zero());
  if constexpr (E.rolling_resistance)
    std::fill(rolling_.begin() + first, rolling_.begin() + last, Vec3::Zero());
}

template <EffectSet E>
void ShearEngine<E>::torques_and_close(std::size_t first_chunk, std::size_t last_chunk,
                                       bool closing) {
  for (std::size_t c = first_chunk; c < last_chunk; ++c) {
    const std::size_t end = std::min(grains_.size(), (c + 1) * kChunk);
    for (std::size_t i = c * kChunk; i < end; ++i) {
      Vec3 roll = Vec3::Zero();
      if constexpr (E.rolling_resistance) roll = rolling_[i];
      grains_.torque[i] = -grains_.radius[i] * lever_[i] + roll;
    }
    if (closing) close_chunk(c);
  }
}

template <EffectSet E>
void ShearEngine<E>::gather_chunk(std::size_t c, bool closing) {
  // The pairs where the grain is second from earlier rows, its own row, then those from later
  // rows (pairs across the sliding boundary): the direct loop's order.
  const std::size_t end = std::min(grains_.size(), (c + 1) * kChunk);
  for (std::size_t i = c * kChunk; i < end; ++i) {
    Vec3 f = Vec3::Zero(), arm = Vec3::Zero(), roll = Vec3::Zero();
    auto incoming = [&](std::uint32_t k) {
      f -= output_[k].force;
      arm += output_[k].normal_cross_tangential;
      if constexpr (E.rolling_resistance) roll -= output_[k].rolling_torque;
    };
    std::uint32_t q = list_.incoming_start[i];
    const std::uint32_t q_end = list_.incoming_start[i + 1];
    for (; q < q_end && list_.incoming_pair[q] < list_.row_start[i]; ++q)
      incoming(list_.incoming_pair[q]);
    for (std::uint32_t k = list_.row_start[i]; k < list_.row_start[i + 1]; ++k) {
      f += output_[k].force;
      arm += output_[k].normal_cross_tangential;
      if constexpr (E.rolling_resistance) roll += output_[k].rolling_torque;
    }
    for (; q < q_end; ++q) incoming(list_.incoming_pair[q]);
    grains_.force[i] = f;
    grains_.torque[i] = -grains_.radius[i] * arm + roll;
  }
  if (closing) close_chunk(c);
}

// The pairs of one chunk through the one-pair evaluator (the effects).
template <EffectSet E>
template <bool kDirect>
void ShearEngine<E>::scalar_chunk(std::size_t c) {
  PairTally tally;
  PairOutput<E> local;
  const std::size_t end = std::min(grains_.size(), (c + 1) * kChunk);
  for (std::size_t i = c * kChunk; i < end; ++i) {
    const Vec3 r_i = grains_.position[i];
    const Vec3 u_i = grains_.velocity[i];
    const Vec3 w_i = grains_.angular_velocity[i];
    const double radius_i = grains_.radius[i], mass_i = grains_.mass[i];
    // Grain i's sums so far (the pairs of earlier rows), carried in registers along its row.
    [[maybe_unused]] Vec3 force_i, lever_i, rolling_i;
    if constexpr (kDirect) {
      force_i = grains_.force[i];
      lever_i = lever_[i];
      if constexpr (E.rolling_resistance) rolling_i = rolling_[i];
    }
    for (std::uint32_t k = list_.row_start[i]; k < list_.row_start[i + 1]; ++k) {
      const std::uint32_t j = list_.neighbor[k];
      const Vec3 d = box_.minimum_image(r_i - grains_.position[j]);
      // Computed only for interacting pairs. The explicit Vec3 return type matters: with a
      // deduced one the lambda would return an Eigen expression over a dead temporary.
      const auto v_rel = [&]() -> Vec3 {
        return u_i - grains_.velocity[j] + box_.affine_velocity(d);
      };
      PairOutput<E>& out = kDirect ? local : output_[k];
      const bool interacting =
          evaluate_pair<E>(constants_, {radius_i, grains_.radius[j], mass_i, grains_.mass[j]}, d,
                           v_rel, w_i, grains_.angular_velocity[j], history_[k], out, tally);
      if (kDirect && interacting) {
        // One thread: Newton's third law applied at once, in the same order as the gather.
        force_i += out.force;
        grains_.force[j] -= out.force;
        lever_i += out.normal_cross_tangential;
        lever_[j] += out.normal_cross_tangential;
        if constexpr (E.rolling_resistance) {
          rolling_i += out.rolling_torque;
          rolling_[j] -= out.rolling_torque;
        }
      }
    }
    if constexpr (kDirect) {
      grains_.force[i] = force_i;
      lever_[i] = lever_i;
      if constexpr (E.rolling_resistance) rolling_[i] = rolling_i;
    }
  }
  tallies_[c] = tally;
}

// The pairs of one chunk: the apart ones settled at once, the touching ones gathered into batches
// whose results are applied in pair order (the order of the one-pair loop: the same sums).
template <EffectSet E>
template <bool kDirect>
void ShearEngine<E>::batched_chunk(std::size_t c, std::uint32_t own_begin, std::uint32_t own_end) {
  PairTally tally;
  ContactBatch batch;
  const std::size_t end = std::min(grains_.size(), (c + 1) * kChunk);
  for (std::size_t i = c * kChunk; i < end; ++i) {
    const Vec3 r_i = grains_.position[i];
    const double radius_i = grains_.radius[i];
    for (std::uint32_t k = list_.row_start[i]; k < list_.row_start[i + 1]; ++k) {
      const std::uint32_t j = list_.neighbor[k];
      const Vec3 d = box_.minimum_image(r_i - grains_.position[j]);
      const double radius_j = grains_.radius[j];
      const double contact = radius_i + radius_j;
      if (!(d.squaredNorm() < contact * contact)) {
        PairHistory<E>& h = history_[k];
        if (h.tangential_stiffness != 0) h = PairHistory<E>{};
        if constexpr (!kDirect) output_[k] = PairOutput<E>{};
        continue;
      }
      const PairHistory<E>& h = history_[k];
      batch.add(k, static_cast<std::uint32_t>(i), j, d, radius_i, radius_j, grains_.mass[i],
                grains_.mass[j],
                grains_.velocity[i] - grains_.velocity[j] + box_.affine_velocity(d),
                radius_i * grains_.angular_velocity[i] + radius_j * grains_.angular_velocity[j],
                h.tangential_force, h.tangential_stiffness);
      if (batch.full()) flush_batch<kDirect>(batch, tally, own_begin, own_end);
    }
  }
  flush_batch<kDirect>(batch, tally, own_begin, own_end);
  tallies_[c] = tally;
}

template <EffectSet E>
template <bool kDirect>
void ShearEngine<E>::flush_batch(ContactBatch& batch, PairTally& tally, std::uint32_t own_begin,
                                 std::uint32_t own_end) {
  batch.evaluate(constants_);
  for (std::size_t m = 0; m < batch.size; ++m) {
    const std::uint32_t k = batch.pair[m], i = batch.row[m], j = batch.col[m];
    PairHistory<E>& h = history_[k];
    h.tangential_force = Vec3(batch.ftx[m], batch.fty[m], batch.ftz[m]);
    h.tangential_stiffness = batch.stiffness[m];
    const Vec3 force(batch.fx[m], batch.fy[m], batch.fz[m]);
    const Vec3 lever(batch.lx[m], batch.ly[m], batch.lz[m]);
    tally.add_contact(force, Vec3(batch.dx[m], batch.dy[m], batch.dz[m]), batch.overlap[m],
                      batch.radius_i[m], batch.radius_j[m]);
    if constexpr (kDirect) {
      grains_.force[i] += force;
      lever_[i] += lever;
      if (j >= own_begin && j < own_end) {
        grains_.force[j] -= force;
        lever_[j] += lever;
      }
    } else {
      output_[k].force = force;
      output_[k].normal_cross_tangential = lever;
    }
  }
  batch.size = 0;
}

template <EffectSet E>
void ShearEngine<E>::find_foreign_pairs() {
  // One pass over the rows in order: each thread's lists come out ascending in the pair index.
  foreign_.assign(split_.parts(), ForeignPairs{});
  std::vector<std::uint32_t> part_of_chunk(chunk_count());
  for (std::uint32_t t = 0; t < split_.parts(); ++t)
    std::fill(part_of_chunk.begin() + split_.begin(t), part_of_chunk.begin() + split_.end(t), t);
  for (std::uint32_t i = 0; i < list_.grains(); ++i) {
    const std::uint32_t row_part = part_of_chunk[i / kChunk];
    for (std::uint32_t k = list_.row_start[i]; k < list_.row_start[i + 1]; ++k) {
      const std::uint32_t part = part_of_chunk[list_.neighbor[k] / kChunk];
      if (part == row_part) continue;
      ForeignPairs& f = foreign_[part];
      (row_part < part ? f.below : f.above).push_back({k, i});
      (row_part < part ? f.below_history : f.above_history).push_back(history_[k]);
    }
  }
}

// The foreign pairs' forces on this thread's grains (the second of each pair), through the
// one-pair evaluator, which gives the batch's bits; their stress is the row owner's to count.
template <EffectSet E>
void ShearEngine<E>::evaluate_foreign(const std::vector<ForeignPair>& pairs,
                                      std::vector<PairHistory<E>>& springs) {
  PairTally ignored;
  PairOutput<E> out;
  for (std::size_t m = 0; m < pairs.size(); ++m) {
    const std::uint32_t i = pairs[m].row, j = list_.neighbor[pairs[m].pair];
    const Vec3 d = box_.minimum_image(grains_.position[i] - grains_.position[j]);
    const auto v_rel = [&]() -> Vec3 {
      return grains_.velocity[i] - grains_.velocity[j] + box_.affine_velocity(d);
    };
    if (evaluate_pair<E>(constants_,
                         {grains_.radius[i], grains_.radius[j], grains_.mass[i], grains_.mass[j]},
                         d, v_rel, grains_.angular_velocity[i], grains_.angular_velocity[j],
                         springs[m], out, ignored)) {
      grains_.force[j] -= out.force;
      lever_[j] += out.normal_cross_tangential;
    }
  }
}

template <EffectSet E>
void ShearEngine<E>::own_forces(std::size_t me) {
  const auto start = std::chrono::steady_clock::now();
  const std::size_t n = grains_.size();
  const std::size_t first_chunk = split_.begin(me), last_chunk = split_.end(me);
  const auto first = static_cast<std::uint32_t>(std::min(n, first_chunk * kChunk));
  const auto last = static_cast<std::uint32_t>(std::min(n, last_chunk * kChunk));
  clear_sums(first, last);
  ForeignPairs& foreign = foreign_[me];
  // Pair order for every grain: the rows below this range, its own rows, the rows above.
  evaluate_foreign(foreign.below, foreign.below_history);
  for (std::size_t c = first_chunk; c < last_chunk; ++c) batched_chunk<true>(c, first, last);
  evaluate_foreign(foreign.above, foreign.above_history);
  split_.record(me,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

template <EffectSet E>
void ShearEngine<E>::own_close(std::size_t me, bool closing) {
  const auto start = std::chrono::steady_clock::now();
  torques_and_close(split_.begin(me), split_.end(me), closing);
  split_.record(me,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

template <EffectSet E>
void ShearEngine<E>::reduce_tallies() {
  Tensor3 contact;
  step_dissipated_j_ = 0;
  for (const PairTally& t : tallies_) {
    step_dissipated_j_ += t.dissipated_j;
    contact += t.contact_stress;
    max_overlap_ = std::max(max_overlap_, t.max_overlap);
    overlap_too_large_ = overlap_too_large_ || t.overlap_too_large;
  }
  step_stress_ = contact;
}

template <EffectSet E>
void ShearEngine<E>::control() {
  for (const Tensor3& t : kinetic_) step_stress_ += t;  // kinetic part, from the closing kick
  step_stress_ = step_stress_ * (1.0 / box_.volume());
  stress_sum_ += step_stress_;
  steps_averaged_ += 1;
  const double volume = box_.volume();
  box_.strain_rate = controller_.rates(phase_, box_.strain_rate, step_stress_,
                                       grain_volume_ / volume, box_.length, dt_);
  if (phase_ == Phase::kShear && overlap_too_large_) {
    std::ostringstream what;
    what << "an overlap exceeded a grain radius at step " << clock_.step
         << " (max overlap / d = " << max_overlap_ / mean_diameter_
         << "): the time step is too large for this state";
    throw NumericalError(what.str());
  }
  overlap_too_large_ = false;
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
  for (double s : step_stress_.c) {
    if (!std::isfinite(s))
      throw NumericalError("the stress is not finite at step " + std::to_string(clock_.step));
  }
  if (!std::isfinite(box_.length.y()) || box_.length.y() <= 0)
    throw NumericalError("the cell height diverged at step " + std::to_string(clock_.step));
}

template <EffectSet E>
Measurement ShearEngine<E>::measure() const {
  Measurement m;
  const std::size_t n = grains_.size();
  m.stress_pa = steps_averaged_ ? stress_sum_ * (1.0 / steps_averaged_) : step_stress_;
  m.mu_eff = m.stress_pa(1, 1) != 0 ? -m.stress_pa(0, 1) / m.stress_pa(1, 1) : 0;
  m.solid_fraction = grain_volume_ / box_.volume();
  m.cell_length_m = box_.length;
  m.steps_averaged = steps_averaged_;
  m.max_overlap_over_d = max_overlap_ / mean_diameter_;
  m.pairs_per_grain = static_cast<double>(list_.pairs()) / n;

  std::vector<std::uint32_t> contacts(n, 0);
  std::size_t total = 0, bridges = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::uint32_t k = list_.row_start[i]; k < list_.row_start[i + 1]; ++k) {
      const std::uint32_t j = list_.neighbor[k];
      const Vec3 d = box_.minimum_image(grains_.position[i] - grains_.position[j]);
      const double contact = grains_.radius[i] + grains_.radius[j];
      if (d.squaredNorm() < contact * contact) {
        ++contacts[i];
        ++contacts[j];
        ++total;
      }
      if constexpr (E.capillary) bridges += history_[k].bonded ? 1 : 0;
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
    kinetic += 0.5 * grains_.mass[i] * grains_.velocity[i].squaredNorm() +
               0.5 / grains_.inverse_inertia(i) * grains_.angular_velocity[i].squaredNorm();
  }
  m.kinetic_energy_j = kinetic;
  return m;
}

template <EffectSet E>
EnergyReport ShearEngine<E>::energy() const {
  EnergyReport e;
  const std::size_t n = grains_.size();
  for (std::size_t i = 0; i < n; ++i) {
    e.kinetic_j += 0.5 * grains_.mass[i] * grains_.velocity[i].squaredNorm() +
                   0.5 / grains_.inverse_inertia(i) * grains_.angular_velocity[i].squaredNorm();
  }
  const double e_star = constants_.effective_modulus;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::uint32_t k = list_.row_start[i]; k < list_.row_start[i + 1]; ++k) {
      const std::uint32_t j = list_.neighbor[k];
      const Vec3 d = box_.minimum_image(grains_.position[i] - grains_.position[j]);
      const double contact = grains_.radius[i] + grains_.radius[j];
      const double r_star = grains_.radius[i] * grains_.radius[j] / contact;
      const double gap = d.norm() - contact;
      if (gap < 0) {
        e.elastic_normal_j += 8.0 / 15.0 * e_star * std::sqrt(r_star) * std::pow(-gap, 2.5);
      }
      const PairHistory<E>& h = history_[k];
      if (h.tangential_stiffness > 0)
        e.elastic_tangential_j += h.tangential_force.squaredNorm() / (2 * h.tangential_stiffness);
      if constexpr (E.capillary) {
        if (h.bonded && gap <= constants_.rupture_distance) {
          const double f0 =
              formulas::pair_capillary_force_max(constants_.surface_tension_cos, r_star);
          e.capillary_j +=
              capillary::bridge_energy(constants_.law, f0, r_star, constants_.bridge_volume,
                                       std::max(gap, 0.0), constants_.rupture_distance) +
              (gap < 0 ? f0 * gap : 0.0);
        }
      }
    }
  }
  e.audited = E.energy_audit;
  e.boundary_work_j = boundary_work_j_;
  e.dissipated_j = dissipated_j_;
  return e;
}

template <EffectSet E>
template <class Self, class Visit>
void ShearEngine<E>::for_each_checkpoint_field(Self& self, Visit&& visit) {
  visit(self.clock_);
  visit(self.phase_);
  visit(self.shear_rate_);
  visit(self.box_);
  for_each_grain_array(self.grains_, visit);
  visit(self.list_.row_start);
  visit(self.list_.neighbor);
  visit(self.list_.incoming_start);
  visit(self.list_.incoming_pair);
  visit(self.history_);
  visit(self.displacement_);
  visit(self.max_displacement_);
  visit(self.affine_since_build_);
  visit(self.controller_.approach_done);
  visit(self.step_stress_);
  visit(self.stress_sum_);
  visit(self.steps_averaged_);
  visit(self.max_overlap_);
  visit(self.boundary_work_j_);
  visit(self.dissipated_j_);
}

template <EffectSet E>
std::string ShearEngine<E>::save() const {
  BinaryWriter w;
  w.put_string("meniscus-engine-checkpoint-v1");
  w.put(E);
  for_each_checkpoint_field(*this, [&w](const auto& field) { w.put_field(field); });
  return w.take();
}

template <EffectSet E>
void ShearEngine<E>::load(const std::string& bytes) {
  BinaryReader r(bytes);
  if (r.get_string() != "meniscus-engine-checkpoint-v1")
    throw InputError("checkpoint", "not an engine checkpoint of this version");
  if (!(r.get<EffectSet>() == E))
    throw InputError("checkpoint", "the checkpoint was written with other effects");
  for_each_checkpoint_field(*this, [&r](auto& field) { r.get_field(field); });
  if (!r.at_end()) throw InputError("checkpoint", "trailing bytes: corrupt checkpoint");
  if (grains_.size() != params_.grains.count || list_.grains() != grains_.size())
    throw InputError("checkpoint", "the checkpoint does not match the scene (grain count)");
  derive_from_grains();
  cache_inverses();
  overlap_too_large_ = false;
  displacement_.resize(grains_.size(), Vec3::Zero());
  lever_.assign(grains_.size(), Vec3::Zero());
  if constexpr (E.rolling_resistance) rolling_.assign(grains_.size(), Vec3::Zero());
  after_list_changed();
}

}  // namespace meniscus::dem
