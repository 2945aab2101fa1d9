#include "meniscus/runner/output.hpp"

#include <iomanip>
#include <stdexcept>

#include "meniscus/common/csv_writer.hpp"
#include "meniscus/proto/json.hpp"
#include "meniscus/runner/series.hpp"

namespace meniscus::runner {

namespace {
// Optional summary fields that users read as null when the run has no such thing (dry runs).
constexpr const char* kNullable[] = {"reduced_pressure", "bridges_per_particle",
                                     "rupture_distance_over_d", "capillary_force_n"};
}  // namespace

std::string summary_to_json(const meniscus::v1::Summary& summary) {
  std::string json = proto::to_json(summary, {.indented = true});
  // Absent optional fields are left out by protobuf; users read them as explicit nulls.
  const auto reflection = summary.GetReflection();
  const auto descriptor = summary.GetDescriptor();
  std::string nulls;
  for (const char* key : kNullable) {
    const auto* field = descriptor->FindFieldByName(key);
    if (field && !reflection->HasField(summary, field))
      nulls += std::string(",\n \"") + key + "\": null";
  }
  const auto close = json.find_last_of('}');
  if (close != std::string::npos && !nulls.empty()) {
    auto end = json.find_last_not_of(" \n", close - 1);
    json.insert(end + 1, nulls);
  }
  return json;
}

std::string series_csv_header() {
  std::string header;
  for (const SeriesColumn& column : kSeriesColumns)
    (header += header.empty() ? "" : ",") += column.name;
  return header;
}

void write_series_csv(std::ostream& out, const std::vector<SeriesRow>& series) {
  out << series_csv_header() << "\n" << std::setprecision(10);
  CsvWriter csv(out);
  for (const SeriesRow& row : series) {
    for (const SeriesColumn& column : kSeriesColumns) csv.cell(row.*column.value);
    csv.end_record();
  }
}

void write_morphology_csv(std::ostream& out, const std::vector<MorphologyRow>& rows) {
  CsvWriter csv(out);
  csv.cell("strain").cell("bridges_per_grain").cell("liquid_volume_per_bridge_m3");
  csv.cell("merged_liquid_fraction");
  if (!rows.empty()) {
    for (const auto& c : rows.front().morphology.classes())
      csv.cell(c.name() + "_count").cell(c.name() + "_frequency");
  }
  csv.end_record();
  out << std::setprecision(10);
  for (const MorphologyRow& row : rows) {
    const auto& m = row.morphology;
    csv.cell(row.strain).cell(m.bridges_per_grain()).cell(m.liquid_volume_per_bridge_m3());
    csv.cell(m.merged_liquid_fraction());
    for (const auto& c : m.classes()) csv.cell(c.count()).cell(c.frequency());
    csv.end_record();
  }
}

}  // namespace meniscus::runner
