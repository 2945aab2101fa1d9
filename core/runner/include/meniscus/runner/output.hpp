#pragma once
// The files a run leaves: summary.json (protobuf JSON of meniscus.v1.Summary, with null for the
// fields a dry run does not have) and timeseries.csv (one row per sample, units in the header).
#include <ostream>
#include <string>
#include <vector>

#include "meniscus/runner/runner.hpp"

namespace meniscus::runner {

std::string summary_to_json(const meniscus::v1::Summary& summary);
void write_series_csv(std::ostream& out, const std::vector<SeriesRow>& series);
std::string series_csv_header();

}  // namespace meniscus::runner
