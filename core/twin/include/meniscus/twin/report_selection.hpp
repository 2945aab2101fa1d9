#pragma once
// Which steady states and comparisons the twin's figures show (`meniscus report` and the
// dashboard): the experiments of the chosen material, liquid content and run; the simulations of
// the chosen material, or of the same material as a chosen experiment; the comparisons of the
// chosen experiments.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "meniscus/twin/comparator.hpp"
#include "meniscus/twin/steady_point.hpp"

namespace meniscus::twin {

struct ReportFilter {
  std::string material;                  // the sample's (scene's) name contains this; empty: any
  std::optional<double> liquid_content;  // within 10 %; 0 selects dry ones
  std::uint64_t run_id = 0;              // only this run's experiments (0: every run)
};

struct ReportSelection {
  std::vector<SteadyPoint> experiments;
  // Every simulation when neither a material nor a run is chosen.
  std::vector<SteadyPoint> simulations;
  std::vector<v1::Comparison> comparisons;
};

// The filter's liquid content rule: within 10 % of `wanted`, exactly 0 for 0, any without one.
bool liquid_content_matches(double liquid_content, const std::optional<double>& wanted);
// A name is selected by --material when it contains it (every name when it is empty).
bool material_matches(std::string_view name, std::string_view wanted);

ReportSelection select_for_report(std::span<const SteadyPoint> points,
                                  std::span<const v1::Comparison> comparisons,
                                  const ReportFilter& filter);

}  // namespace meniscus::twin
