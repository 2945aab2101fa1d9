#include "meniscus/twin/report_selection.hpp"

#include <algorithm>
#include <cmath>

namespace meniscus::twin {
namespace {

bool liquid_content_selected(const SteadyPoint& p, const std::optional<double>& wanted) {
  return liquid_content_matches(p.material.liquid_content, wanted);
}

}  // namespace

bool liquid_content_matches(double liquid_content, const std::optional<double>& wanted) {
  if (!wanted) return true;
  if (*wanted == 0) return liquid_content == 0;
  return std::abs(liquid_content - *wanted) <= 0.1 * *wanted;
}

bool material_matches(std::string_view name, std::string_view wanted) {
  return name.find(wanted) != std::string_view::npos;
}

ReportSelection select_for_report(std::span<const SteadyPoint> points,
                                  std::span<const v1::Comparison> comparisons,
                                  const ReportFilter& filter) {
  ReportSelection selection;
  for (const auto& p : points) {
    if (p.source == Source::kExperiment && material_matches(p.material_name, filter.material) &&
        liquid_content_selected(p, filter.liquid_content) &&
        (filter.run_id == 0 || p.owner_id == filter.run_id))
      selection.experiments.push_back(p);
  }
  const bool every_material = filter.material.empty() && filter.run_id == 0;
  for (const auto& p : points) {
    if (p.source != Source::kSimulation || !liquid_content_selected(p, filter.liquid_content))
      continue;
    bool selected = every_material || (!filter.material.empty() &&
                                       material_matches(p.material_name, filter.material));
    for (const auto& e : selection.experiments)
      selected = selected || same_material(e.material, p.material, {});
    if (selected) selection.simulations.push_back(p);
  }
  for (const auto& c : comparisons) {
    const bool selected = std::any_of(
        selection.experiments.begin(), selection.experiments.end(),
        [&](const SteadyPoint& e) { return e.steady_state_id == c.experiment_steady_state_id(); });
    if (selected) selection.comparisons.push_back(c);
  }
  return selection;
}

}  // namespace meniscus::twin
