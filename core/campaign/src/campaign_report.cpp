#include "meniscus/campaign/campaign_report.hpp"

#include <set>

namespace meniscus::campaign {

CampaignReport campaign_report(const v1::CampaignStatus& status,
                               std::span<const v1::SteadyStateRecord> experiments,
                               const CampaignReportOptions& options) {
  CampaignReport report;
  report.cells = report_cells(status);
  report.cohesion = cohesion_table(report.cells, options.cohesion);
  const ExperimentMatches matches =
      matching_experiments(report.cells, experiments, options.tolerances);
  std::set<const v1::SteadyStateRecord*> overlaid;
  for (const auto& matched : matches) overlaid.insert(matched.begin(), matched.end());
  report.experiment_points = overlaid.size();
  report.figures = campaign_figures(report.cells, report.cohesion, matches, options.line_points);
  return report;
}

}  // namespace meniscus::campaign
