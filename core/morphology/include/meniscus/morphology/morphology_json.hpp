#pragma once
// The JSON of a morphology: the `classes` list that `meniscus morphology --json` prints and that a
// scene's summary.json is to carry, and the whole tomography report.
#include <nlohmann/json.hpp>

#include "meniscus/morphology/class_table.hpp"
#include "meniscus/morphology/tomography_analysis.hpp"

namespace meniscus::morphology {

// [{"name", "beads", "contacts", "count", "frequency", "volume_m3", "per_bead"}, ...], every class
// in kMorphologyClasses order.
nlohmann::ordered_json classes_json(const ClassTable& table);

// {"file", "beads", "liquid_content", "classes", "merged_liquid_fraction", "unattached",
//  "mean_diameter_m", "voxels_per_diameter", "strain", "nominal_liquid_content", "warnings"};
// strain and nominal_liquid_content are null when the volume's file does not give them.
nlohmann::ordered_json tomography_json(const TomographyMorphology& morphology);

}  // namespace meniscus::morphology
