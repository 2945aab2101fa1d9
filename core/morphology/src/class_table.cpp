#include "meniscus/morphology/class_table.hpp"

namespace meniscus::morphology {

ClassTable tabulate(std::span<const LiquidBody> bodies, std::size_t grains_in_sample) {
  ClassTable table;
  std::vector<double> grain_sum(kMorphologyClasses.size(), 0);
  std::vector<double> bridge_sum(kMorphologyClasses.size(), 0);
  for (const MorphologyClass morphology : kMorphologyClasses) {
    table.rows.push_back(ClassRow{.morphology = morphology});
  }
  double merged_volume = 0;
  for (const LiquidBody& body : bodies) {
    table.liquid_volume_m3 += body.volume_m3;
    const auto morphology = classify(body.grains, body.bridges);
    if (!morphology) {
      ++table.unattached;
      table.unattached_volume_m3 += body.volume_m3;
      continue;
    }
    const auto k = static_cast<std::size_t>(*morphology);
    ClassRow& row = table.rows[k];
    ++row.count;
    row.volume_m3 += body.volume_m3;
    grain_sum[k] += static_cast<double>(body.grains);
    bridge_sum[k] += static_cast<double>(body.bridges);
    ++table.morphologies;
    if (*morphology != MorphologyClass::bridge) merged_volume += body.volume_m3;
  }
  for (std::size_t k = 0; k < table.rows.size(); ++k) {
    ClassRow& row = table.rows[k];
    if (const auto shape = shape_of(row.morphology)) {
      row.beads = static_cast<double>(shape->grains);
      row.contacts = static_cast<double>(shape->bridges);
    } else if (row.count > 0) {
      row.beads = grain_sum[k] / static_cast<double>(row.count);
      row.contacts = bridge_sum[k] / static_cast<double>(row.count);
    }
    if (table.morphologies > 0) {
      row.frequency = static_cast<double>(row.count) / static_cast<double>(table.morphologies);
    }
    if (grains_in_sample > 0) {
      row.per_bead = static_cast<double>(row.count) / static_cast<double>(grains_in_sample);
    }
  }
  if (table.liquid_volume_m3 > 0)
    table.merged_liquid_fraction = merged_volume / table.liquid_volume_m3;
  return table;
}

}  // namespace meniscus::morphology
