#pragma once
// The liquid's morphology at each sample of a run whose scene asks for it (output.morphology):
// the engine's bridges, their half-filling angles (toroidal bridge of the scene's volume), their
// clusters by the rule the tomography shares (core/morphology), and the summary's average over
// the steady window.
#include <array>
#include <span>

#include "meniscus/dem/engine.hpp"
#include "meniscus/morphology/class_rule.hpp"
#include "meniscus/v1/morphology.pb.h"

namespace meniscus::runner {

// One sample, as sums, so that samples average by adding; trivially copyable, for the checkpoint.
struct MorphologySample {
  static constexpr std::size_t kClasses = morphology::kMorphologyClasses.size();
  std::array<double, kClasses> count{};      // clusters of each class
  std::array<double, kClasses> volume_m3{};  // their liquid
  std::array<double, kClasses> grains{};     // summed over the class's clusters
  std::array<double, kClasses> bridges{};
  double clusters = 0;  // with a class
  double liquid_volume_m3 = 0;
  double merged_volume_m3 = 0;  // in clusters of more than one bridge
  double bridge_count = 0;      // bridges in the sample
  // Grains holding 0, 1, ... kMaxBridgesPerGrain bridges (the last bin: that many or more).
  static constexpr std::size_t kMaxBridgesPerGrain = 15;
  std::array<double, kMaxBridgesPerGrain + 1> grains_with_bridges{};
};

// The clusters of `engine`'s bridges now. Every bridge holds the scene's bridge volume.
MorphologySample sample_morphology(const dem::Engine& engine);

// The average of `samples` (the steady window's) into summary.json's morphology.
v1::SimulatedMorphology summarize_morphology(std::span<const MorphologySample> samples,
                                             std::size_t grains);

}  // namespace meniscus::runner
