#pragma once
// Everything `meniscus campaign report` shows of a campaign, from its status and the stored
// experiment steady states: the done cells, the cohesion table and the figures (Fig. 6a, 6b, 8,
// 9 of the seed paper). Pure: the CLI fetches the messages and writes the files.
#include <cstddef>
#include <span>
#include <vector>

#include "meniscus/campaign/campaign_figures.hpp"
#include "meniscus/campaign/cohesion_table.hpp"
#include "meniscus/campaign/report_cells.hpp"
#include "meniscus/twin/comparator.hpp"
#include "meniscus/twin/report_data.hpp"
#include "meniscus/v1/campaign.pb.h"
#include "meniscus/v1/twin.pb.h"

namespace meniscus::campaign {

struct CampaignReportOptions {
  CohesionOptions cohesion;
  twin::MatchTolerances tolerances;  // liquid content and P* of the experiment points
  int line_points = 40;
};

struct CampaignReport {
  ReportCells cells;
  std::vector<CohesionRow> cohesion;
  std::vector<twin::FigureData> figures;  // fig6a, fig6b, fig8, fig9
  std::size_t experiment_points = 0;      // stored experiment steady states overlaid
};

CampaignReport campaign_report(const v1::CampaignStatus& status,
                               std::span<const v1::SteadyStateRecord> experiments,
                               const CampaignReportOptions& options = {});

}  // namespace meniscus::campaign
