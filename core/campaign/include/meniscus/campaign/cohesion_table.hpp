#pragma once
// Per liquid content of a campaign: the Eq. 9 fit of its quasistatic friction and Rumpf's
// estimate of the same cohesion (Eq. 10, physics.md section 7). The numbers of Fig. 8, Fig. 9 and
// the report's cohesion table.
#include <optional>
#include <vector>

#include "meniscus/campaign/cohesion_fit.hpp"
#include "meniscus/campaign/report_cells.hpp"
#include "meniscus/rheology/fits.hpp"

namespace meniscus::campaign {

using rheology::Estimate;

struct CohesionOptions {
  double min_reduced_pressure =
      2;  // Eq. 9 is fitted over P* >= this: where the paper finds it holds
  double coordination =
      rheology::kPaperCoordination;  // Z of Eq. 10: the cells do not report theirs
};

struct CohesionRow {
  double liquid_content = 0;
  std::vector<QuasistaticPoint> quasistatic;  // the lowest-I cell of every P*, ascending P*
  CohesionFit fit;                            // over the P* >= the minimum
  Estimate solid_fraction;                    // phi of Eq. 10: mean over the fit's points
  std::optional<Estimate> dry_friction;       // mu_d of Eq. 10
  std::optional<Estimate> rumpf_cohesion;     // Eq. 10; absent without mu_d
};

// The dry cells' mu_eff at their lowest I; nullopt when the campaign has no dry cell.
std::optional<Estimate> dry_friction(const ReportCells& cells);

// One row per liquid content, ascending. mu_d is dry_friction(cells) when the campaign has dry
// cells, else the row's own mu_MC. phi is the mean over the fit's points (every P* when none
// reaches the minimum), inverse-variance weighted when the cells give errors.
std::vector<CohesionRow> cohesion_table(const ReportCells& cells,
                                        const CohesionOptions& options = {});

}  // namespace meniscus::campaign
