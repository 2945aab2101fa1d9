#include "campaign_report_files.hpp"

#include <fmt/format.h>

#include <optional>
#include <sstream>

#include "meniscus/common/atomic_file.hpp"
#include "meniscus/common/csv_writer.hpp"
#include "report_writer.hpp"

namespace meniscus::cli {
namespace {

using campaign::CohesionRow;
using rheology::Estimate;

std::optional<Estimate> mu_mc_of(const CohesionRow& row) {
  if (!row.fit.fit) return std::nullopt;
  return row.fit.fit->mu_mc;
}

std::optional<Estimate> cohesion_of(const CohesionRow& row) {
  if (!row.fit.fit) return std::nullopt;
  return row.fit.fit->cohesion;
}

void add_cells(std::vector<std::string>& cells, const std::optional<Estimate>& estimate) {
  cells.push_back(estimate ? csv_number(estimate->value) : "");
  cells.push_back(estimate ? csv_number(estimate->standard_error) : "");
}

std::string plus_minus(const std::optional<Estimate>& estimate) {
  if (!estimate) return "-";
  return fmt::format("{:.4f} ± {:.4f}", estimate->value, estimate->standard_error);
}

}  // namespace

std::string cohesion_csv(std::span<const CohesionRow> rows) {
  std::ostringstream text;
  CsvWriter csv(text);
  csv.record({"liquid_content", "reduced_pressures", "mu_mc", "mu_mc_err", "cohesion",
              "cohesion_err", "solid_fraction", "solid_fraction_err", "dry_friction",
              "dry_friction_err", "rumpf_cohesion", "rumpf_cohesion_err", "note"});
  for (const CohesionRow& row : rows) {
    std::vector<std::string> cells = {csv_number(row.liquid_content),
                                      std::to_string(row.fit.points.size())};
    add_cells(cells, mu_mc_of(row));
    add_cells(cells, cohesion_of(row));
    add_cells(cells, row.solid_fraction);
    add_cells(cells, row.dry_friction);
    add_cells(cells, row.rumpf_cohesion);
    cells.push_back(row.fit.note);
    csv.record(cells);
  }
  return text.str();
}

std::string cohesion_text(const campaign::CampaignReport& report, double coordination) {
  // liquid content, P* in the fit, mu_MC, C*, phi, Rumpf's C*
  constexpr const char* kColumns = "{:>14}  {:>4}  {:>17}  {:>17}  {:>17}  {:>17}";
  std::string text = fmt::format(kColumns, "liquid content", "n P*", "mu_MC", "C* (Eq. 9)", "phi",
                                 "Rumpf C* (Eq. 10)") +
                     "\n";
  for (const CohesionRow& row : report.cohesion) {
    text += fmt::format(kColumns, fmt::format("{:.4g}", row.liquid_content), row.fit.points.size(),
                        plus_minus(mu_mc_of(row)), plus_minus(cohesion_of(row)),
                        plus_minus(row.solid_fraction), plus_minus(row.rumpf_cohesion));
    text += row.fit.note.empty() ? "\n" : "  (" + row.fit.note + ")\n";
  }
  const std::optional<Estimate> dry = campaign::dry_friction(report.cells);
  text += fmt::format("Rumpf: C* = mu_d Z phi / pi with Z = {:g} and mu_d {}\n", coordination,
                      dry ? "= " + plus_minus(dry) + ", the dry cells' mu_eff at their lowest I"
                          : "= each liquid content's mu_MC (the campaign has no dry cells)");
  return text;
}

std::vector<std::filesystem::path> write_campaign_report(const std::filesystem::path& out_dir,
                                                         const campaign::CampaignReport& report,
                                                         const std::string& gnuplot) {
  std::filesystem::create_directories(out_dir);
  std::vector<std::filesystem::path> written;
  for (const auto& figure : report.figures) {
    const auto files = write_figure(out_dir, figure, gnuplot);
    written.insert(written.end(), files.begin(), files.end());
  }
  written.push_back(out_dir / "cohesion.csv");
  write_file_atomically(written.back(), cohesion_csv(report.cohesion));
  return written;
}

}  // namespace meniscus::cli
