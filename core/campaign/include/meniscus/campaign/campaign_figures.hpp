#pragma once
// The figures of `meniscus campaign report`, the seed paper's Fig. 6a, 6b, 8 and 9, as figure data
// for the CLI's report writer, with the stored experiment steady states of the same material
// overlaid.
#include <span>
#include <vector>

#include "meniscus/campaign/cohesion_table.hpp"
#include "meniscus/campaign/report_cells.hpp"
#include "meniscus/twin/comparator.hpp"
#include "meniscus/twin/report_data.hpp"
#include "meniscus/v1/twin.pb.h"

namespace meniscus::campaign {

// Per series of a ReportCells, the experiments it describes.
using ExperimentMatches = std::vector<std::vector<const v1::SteadyStateRecord*>>;

// An experiment matches a series with the same liquid content within tolerance and the same P*
// (a dry series: no liquid and no P*). A wet series whose grid gives no P* or no liquid content
// matches none: the base scene's values are not in the campaign's status.
ExperimentMatches matching_experiments(const ReportCells& cells,
                                       std::span<const v1::SteadyStateRecord> experiments,
                                       const twin::MatchTolerances& tolerances = {});

// fig6a: mu_eff against I (log I) and fig6b: phi against I, a series per cell series and one per
// its experiments; fig8: mu*_0 against 1/P* per liquid content with the Eq. 9 line of each fit,
// and the lowest-I experiment of each matched series; fig9: the fits' C* against liquid content
// with Rumpf's estimate.
std::vector<twin::FigureData> campaign_figures(const ReportCells& cells,
                                               std::span<const CohesionRow> cohesion,
                                               const ExperimentMatches& experiments,
                                               int line_points = 40);

}  // namespace meniscus::campaign
