#pragma once
// The stress of each step, sigma = (1/V) [sum f_ij (x) r_ij + sum m u (x) u], from the pair
// loop's per-chunk tallies and the closing kick's per-chunk kinetic sums (both reduced in chunk
// order), its average since the last reset, and the overlap guard.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <tuple>
#include <vector>

#include "chunks.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/dem/engine.hpp"
#include "pair_state.hpp"

namespace meniscus::dem {

class StressSampler {
 public:
  void size_for(std::size_t grains) { kinetic_.assign(chunk_count(grains), Tensor3{}); }

  // Where the closing kick of chunk c puts its kinetic sum.
  Tensor3& kinetic_of_chunk(std::size_t c) { return kinetic_[c]; }

  // The contact part of the step's stress, the step's dissipation and the overlaps.
  void reduce(const std::vector<PairTally>& tallies) {
    Tensor3 contact;
    step_dissipated_j_ = 0;
    for (const PairTally& t : tallies) {
      step_dissipated_j_ += t.dissipated_j;
      contact += t.contact_stress;
      contact += t.bridge_stress;
      max_overlap_ = std::max(max_overlap_, t.max_overlap);
      overlap_too_large_ = overlap_too_large_ || t.overlap_too_large;
    }
    step_stress_ = contact;
  }
  // The step's stress completed: its kinetic part from the closing kicks, per volume.
  void add_kinetic(double volume) {
    for (const Tensor3& t : kinetic_) step_stress_ += t;
    step_stress_ = step_stress_ * (1.0 / volume);
  }
  // The initial state's stress (no closing kick yet), so that a measurement before the first
  // step is in Pa; a loose or dense start may overlap: only the shear is checked.
  void start(const Particles& grains, double volume) {
    overlap_too_large_ = false;
    Tensor3 kinetic;
    for (std::size_t i = 0; i < grains.size(); ++i)
      kinetic.add_outer(grains.mass[i] * grains.velocity[i], grains.velocity[i]);
    step_stress_ += kinetic;
    step_stress_ = step_stress_ * (1.0 / volume);
  }
  // The step's stress into the average.
  void accumulate() {
    stress_sum_ += step_stress_;
    steps_averaged_ += 1;
  }
  // In the sheared phase an overlap beyond a grain radius means the time step is too large.
  void check_overlaps(Phase phase, std::uint64_t step, double mean_diameter) {
    if (phase == Phase::kShear && overlap_too_large_) {
      std::ostringstream what;
      what << "an overlap exceeded a grain radius at step " << step
           << " (max overlap / d = " << max_overlap_ / mean_diameter
           << "): the time step is too large for this state";
      throw NumericalError(what.str());
    }
    overlap_too_large_ = false;
  }
  void forget_overlaps() { overlap_too_large_ = false; }
  void reset_averages() {
    stress_sum_ = Tensor3{};
    steps_averaged_ = 0;
    max_overlap_ = 0;
  }

  const Tensor3& step_stress() const { return step_stress_; }
  Tensor3 averaged_stress() const {
    return steps_averaged_ ? stress_sum_ * (1.0 / steps_averaged_) : step_stress_;
  }
  std::uint64_t steps_averaged() const { return steps_averaged_; }
  double max_overlap() const { return max_overlap_; }
  double step_dissipated_j() const { return step_dissipated_j_; }

  // The sampler's part of a checkpoint, in file order.
  template <class Self>
  static auto checkpoint_fields(Self& self) {
    return std::tie(self.step_stress_, self.stress_sum_, self.steps_averaged_, self.max_overlap_);
  }

 private:
  std::vector<Tensor3> kinetic_;  // per chunk, from the closing kick
  Tensor3 step_stress_;           // this step's stress (contact + kinetic) [Pa]
  Tensor3 stress_sum_;
  std::uint64_t steps_averaged_ = 0;
  double max_overlap_ = 0;
  bool overlap_too_large_ = false;
  double step_dissipated_j_ = 0;
};

}  // namespace meniscus::dem
