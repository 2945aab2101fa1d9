#pragma once
// The label values a segmentation gave bead, liquid and air, and the one translation from a file's
// values to phases, which refuses a value that is none of them.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "meniscus/morphology/phase_volume.hpp"

namespace meniscus::morphology {

struct PhaseLabels {
  std::uint32_t bead = 2;
  std::uint32_t liquid = 1;
  std::uint32_t air = 0;
};

// Throws InputError naming `source`, the first voxel (z, y, x) with another value, the value and
// the labels expected.
std::vector<Phase> to_phases(std::span<const std::uint16_t> values, const PhaseLabels& labels,
                             const VolumeShape& shape, const std::string& source);

// The value a phase is written as.
std::uint32_t label_of(Phase phase, const PhaseLabels& labels);

}  // namespace meniscus::morphology
