#include "meniscus/morphology/morphology_json.hpp"

namespace meniscus::morphology {

nlohmann::ordered_json classes_json(const ClassTable& table) {
  nlohmann::ordered_json classes = nlohmann::ordered_json::array();
  for (const ClassRow& row : table.rows) {
    classes.push_back({{"name", name(row.morphology)},
                       {"beads", row.beads},
                       {"contacts", row.contacts},
                       {"count", row.count},
                       {"frequency", row.frequency},
                       {"volume_m3", row.volume_m3},
                       {"per_bead", row.per_bead}});
  }
  return classes;
}

nlohmann::ordered_json tomography_json(const TomographyMorphology& m) {
  const auto optional = [](const std::optional<double>& value) {
    return value ? nlohmann::ordered_json(*value) : nlohmann::ordered_json(nullptr);
  };
  nlohmann::ordered_json out;
  out["file"] = m.source;
  out["beads"] = m.beads;
  out["liquid_content"] = m.liquid_content;
  out["classes"] = classes_json(m.table);
  out["merged_liquid_fraction"] = m.table.merged_liquid_fraction;
  out["unattached"] = {{"count", m.table.unattached}, {"volume_m3", m.table.unattached_volume_m3}};
  out["mean_diameter_m"] = m.mean_diameter_m;
  out["voxels_per_diameter"] = m.voxels_per_diameter;
  out["strain"] = optional(m.metadata.strain);
  out["nominal_liquid_content"] = optional(m.metadata.liquid_content);
  out["warnings"] = m.warnings;
  return out;
}

}  // namespace meniscus::morphology
