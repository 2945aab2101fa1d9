#pragma once
// Eq. 9 on a campaign's points (physics.md section 7, the seed paper's Fig. 8): per liquid
// content, the quasistatic friction mu*_0 against 1/P*, fitted as mu_0 = mu_MC + C* / P* with
// core/rheology's Mohr-Coulomb fit. mu*_0 of a P* is the point of lowest I at that P* (the
// paper's quasistatic runs, I ~ 1e-3); dry points are not part of the fit.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "meniscus/rheology/fits.hpp"

namespace meniscus::campaign {

// One finished cell.
struct CampaignPoint {
  std::optional<double> liquid_content;    // absent: dry
  std::optional<double> reduced_pressure;  // absent: dry
  double inertial_number = 0;
  double mu_eff = 0;
  std::optional<double> mu_eff_err;  // give it for all points or none
  // Carried to the quasistatic points for Rumpf's estimate (Eq. 10); not part of the fit.
  std::optional<double> solid_fraction = std::nullopt;
  std::optional<double> solid_fraction_err = std::nullopt;
};

struct QuasistaticPoint {
  double reduced_pressure = 0;
  double inertial_number = 0;  // the lowest of its P*
  double mu_eff = 0;
  std::optional<double> mu_eff_err;
  std::optional<double> solid_fraction = std::nullopt;
  std::optional<double> solid_fraction_err = std::nullopt;
};

struct CohesionFit {
  double liquid_content = 0;
  std::vector<QuasistaticPoint> points;         // by P*, those with P* >= the minimum
  std::optional<rheology::MohrCoulombFit> fit;  // absent with fewer than 2 P*
  std::string note;                             // why there is no fit
};

// One entry per liquid content, ascending. `min_reduced_pressure`: leave out smaller P* (the paper
// finds Eq. 9 holds for P* >= 2 and overestimates below). Throws InputError for non-finite
// values or errors given for some points only.
std::vector<CohesionFit> fit_cohesion(std::span<const CampaignPoint> points,
                                      double min_reduced_pressure = 0);

}  // namespace meniscus::campaign
