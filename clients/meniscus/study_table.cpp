#include "study_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <sstream>

#include "meniscus/common/csv_writer.hpp"

namespace meniscus::cli {
namespace {

const std::vector<std::string>& table_header() {
  static const std::vector<std::string> header{"label",
                                               "knob",
                                               "value",
                                               "particles",
                                               "strain",
                                               "timestep_fraction",
                                               "stiffness_level",
                                               "kappa",
                                               "cpu_s",
                                               "wall_s",
                                               "mu_eff",
                                               "mu_eff_err",
                                               "solid_fraction",
                                               "solid_fraction_err",
                                               "mu_eff_error_vs_reference",
                                               "mu_eff_error_combined",
                                               "solid_fraction_error_vs_reference",
                                               "solid_fraction_error_combined",
                                               "pareto",
                                               "reference",
                                               "status"};
  return header;
}

std::vector<std::string> table_cells(const StudyRow& row) {
  const v1::Configuration& c = row.configuration.configuration;
  const v1::Summary& s = row.summary;
  auto measured = [&](double v) { return row.ok ? study_number(v) : std::string(); };
  return {row.configuration.label,
          row.configuration.knob,
          row.configuration.value,
          std::to_string(c.particles()),
          study_number(c.strain()),
          study_number(c.timestep_fraction()),
          c.has_stiffness_level() ? study_number(c.stiffness_level()) : "",
          study_number(row.kappa),
          measured(s.cpu_s()),
          measured(s.wall_s()),
          measured(s.mu_eff()),
          measured(s.mu_eff_err()),
          measured(s.solid_fraction()),
          measured(s.solid_fraction_err()),
          study_number(row.error.mu_eff),
          study_number(row.error.mu_eff_combined),
          study_number(row.error.solid_fraction),
          study_number(row.error.solid_fraction_combined),
          row.pareto ? "1" : "0",
          row.is_reference ? "1" : "0",
          s.status()};
}

}  // namespace

std::string study_csv(const std::vector<StudyRow>& rows) {
  std::ostringstream text;
  CsvWriter csv(text);
  csv.record(table_header());
  for (const StudyRow& row : rows) csv.record(table_cells(row));
  return text.str();
}

void print_table(std::ostream& out, const std::vector<StudyRow>& rows) {
  std::vector<std::vector<std::string>> lines{table_header()};
  for (const StudyRow& row : rows) lines.push_back(table_cells(row));
  std::vector<std::size_t> width(table_header().size(), 0);
  for (const auto& cells : lines)
    for (std::size_t k = 0; k < cells.size(); ++k) width[k] = std::max(width[k], cells[k].size());
  for (const auto& cells : lines) {
    std::string text;
    for (std::size_t k = 0; k < cells.size(); ++k) {
      // Names left-aligned, numbers right-aligned.
      const bool text_column = k < 3 || k + 1 == cells.size();
      text += text_column ? fmt::format("{:<{}}", cells[k], width[k])
                          : fmt::format("{:>{}}", cells[k], width[k]);
      if (k + 1 < cells.size()) text += "  ";
    }
    out << text.substr(0, text.find_last_not_of(' ') + 1) << "\n";
  }
}

}  // namespace meniscus::cli
