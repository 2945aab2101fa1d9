#include "meniscus/morphology/phase_labels.hpp"

#include "meniscus/common/error.hpp"
#include "meniscus/common/printable.hpp"

namespace meniscus::morphology {

std::vector<Phase> to_phases(std::span<const std::uint16_t> values, const PhaseLabels& labels,
                             const VolumeShape& shape, const std::string& source) {
  std::vector<Phase> phases(values.size());
  for (std::size_t v = 0; v < values.size(); ++v) {
    const std::uint32_t value = values[v];
    if (value == labels.bead) {
      phases[v] = Phase::bead;
    } else if (value == labels.liquid) {
      phases[v] = Phase::liquid;
    } else if (value == labels.air) {
      phases[v] = Phase::air;
    } else {
      const std::size_t x = v % shape.nx;
      const std::size_t y = (v / shape.nx) % shape.ny;
      const std::size_t z = v / (shape.nx * shape.ny);
      throw InputError(printable(source),
                       "unknown label " + std::to_string(value) + " at voxel [z, y, x] = [" +
                           std::to_string(z) + ", " + std::to_string(y) + ", " + std::to_string(x) +
                           "]; expected bead " + std::to_string(labels.bead) + ", liquid " +
                           std::to_string(labels.liquid) + " or air " + std::to_string(labels.air));
    }
  }
  return phases;
}

std::uint32_t label_of(Phase phase, const PhaseLabels& labels) {
  switch (phase) {
    case Phase::bead:
      return labels.bead;
    case Phase::liquid:
      return labels.liquid;
    case Phase::air:
      break;
  }
  return labels.air;
}

}  // namespace meniscus::morphology
