#pragma once
// The files a run leaves: summary.json (protobuf JSON of meniscus.v1.Summary, with null for the
// fields a dry run does not have), timeseries.csv (one row per sample, units in the header) and,
// with output.morphology, morphology.csv (one row per sample: bridges, merged liquid, clusters of
// each class).
#include <ostream>
#include <string>
#include <vector>

#include "meniscus/runner/runner.hpp"

namespace meniscus::runner {

std::string summary_to_json(const meniscus::v1::Summary& summary);
void write_series_csv(std::ostream& out, const std::vector<SeriesRow>& series);
std::string series_csv_header();
// strain, bridges_per_grain, liquid_volume_per_bridge_m3, merged_liquid_fraction, then per class
// `<name>_count` and `<name>_frequency` in the class rule's order.
void write_morphology_csv(std::ostream& out, const std::vector<MorphologyRow>& rows);

}  // namespace meniscus::runner
