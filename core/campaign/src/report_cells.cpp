#include "meniscus/campaign/report_cells.hpp"

#include <algorithm>
#include <optional>

#include "meniscus/campaign/cell_state.hpp"
#include "meniscus/campaign/grid.hpp"

namespace meniscus::campaign {
namespace {

using google::protobuf::Struct;
using google::protobuf::Value;

std::optional<double> grid_number(const Struct& grid, const char* axis) {
  const auto it = grid.fields().find(axis);
  if (it == grid.fields().end() || it->second.kind_case() != Value::kNumberValue)
    return std::nullopt;
  return it->second.number_value();
}

bool grid_dry(const Struct& grid) {
  const auto it = grid.fields().find(kReducedPressure);
  return it != grid.fields().end() && it->second.kind_case() == Value::kStringValue &&
         it->second.string_value() == kDryValue;
}

bool usable(const v1::CampaignCell& cell) {
  return cell.state() == cell_state_name(CellState::kDone) && cell.has_mu_eff() &&
         cell.has_solid_fraction() &&
         (cell.has_measured_inertial_number() || grid_number(cell.grid(), kInertialNumber));
}

CampaignPoint point_of(const v1::CampaignCell& cell) {
  CampaignPoint p;
  p.liquid_content = grid_number(cell.grid(), kLiquidContent);
  p.reduced_pressure = grid_number(cell.grid(), kReducedPressure);
  p.inertial_number = cell.has_measured_inertial_number() ? cell.measured_inertial_number()
                                                 : *grid_number(cell.grid(), kInertialNumber);
  p.mu_eff = cell.mu_eff();
  p.mu_eff_err = cell.has_mu_eff_err() ? std::optional(cell.mu_eff_err()) : std::nullopt;
  p.solid_fraction = cell.solid_fraction();
  p.solid_fraction_err =
      cell.has_solid_fraction_err() ? std::optional(cell.solid_fraction_err()) : std::nullopt;
  return p;
}

bool positive(const std::optional<double>& error) {
  return error && *error > 0;
}

// Errors for all points or none: one missing (or zero) error drops that quantity's errors.
void keep_errors_for_all_or_none(ReportCells& cells) {
  const auto all_positive = [&](std::optional<double> CampaignPoint::*error) {
    return std::all_of(cells.points.begin(), cells.points.end(),
                       [&](const CampaignPoint& p) { return positive(p.*error); });
  };
  for (auto error : {&CampaignPoint::mu_eff_err, &CampaignPoint::solid_fraction_err}) {
    if (all_positive(error)) continue;
    for (auto& p : cells.points) p.*error = std::nullopt;
  }
}

Struct without_inertial_number(Struct grid) {
  grid.mutable_fields()->erase(kInertialNumber);
  return grid;
}

}  // namespace

std::size_t ReportCells::left_out_count() const {
  std::size_t count = 0;
  for (const auto& [state, cells] : left_out) count += cells;
  return count;
}

ReportCells report_cells(const v1::CampaignStatus& status) {
  ReportCells cells;
  std::vector<Struct> keys;  // per point, its series' grid
  for (const auto& cell : status.cells()) {
    if (!usable(cell)) {
      ++cells.left_out[cell.state()];
      continue;
    }
    cells.points.push_back(point_of(cell));
    keys.push_back(without_inertial_number(cell.grid()));
  }
  keep_errors_for_all_or_none(cells);

  for (std::size_t k = 0; k < cells.points.size(); ++k) {
    const std::string label = cell_label(keys[k]);
    auto series = std::find_if(cells.series.begin(), cells.series.end(),
                               [&](const CellSeries& s) { return s.label == label; });
    if (series == cells.series.end()) {
      const CampaignPoint& p = cells.points[k];
      cells.series.push_back(
          {keys[k], label, grid_dry(keys[k]), p.reduced_pressure, p.liquid_content, {}});
      series = std::prev(cells.series.end());
    }
    series->points.push_back(cells.points[k]);
  }
  for (auto& series : cells.series)
    std::stable_sort(series.points.begin(), series.points.end(),
                     [](const CampaignPoint& a, const CampaignPoint& b) {
                       return a.inertial_number < b.inertial_number;
                     });
  return cells;
}

}  // namespace meniscus::campaign
