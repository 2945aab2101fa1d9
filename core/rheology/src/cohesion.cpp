// Cohesion of wet granular materials: Mohr-Coulomb fit, Rumpf estimate, Eq. 11 prediction.
#include <cmath>

#include "argument_checks.hpp"
#include "fit_support.hpp"
#include "meniscus/common/constants.hpp"
#include "meniscus/rheology/fits.hpp"

namespace meniscus::rheology {

using detail::require_finite;
using detail::require_non_negative;
using detail::require_positive;

double mohr_coulomb_friction(double reduced_pressure, double mu_mc, double cohesion) {
  return mu_mc + cohesion / reduced_pressure;
}

double MohrCoulombFit::operator()(double reduced_pressure) const {
  return mohr_coulomb_friction(reduced_pressure, mu_mc.value, cohesion.value);
}

MohrCoulombFit fit_mohr_coulomb(std::span<const DataPoint> points) {
  detail::require_fit_points(points, "reduced pressure", 2, "mu_MC, C*");
  return detail::fit_of<MohrCoulombFit>(
      fit_linear(points, {[](double) { return 1.0; }, [](double p_star) { return 1.0 / p_star; }}),
      &MohrCoulombFit::mu_mc, &MohrCoulombFit::cohesion);
}

double rumpf_cohesion(double dry_friction, double coordination, double solid_fraction) {
  require_finite("dry_friction", dry_friction);
  require_non_negative("coordination", coordination);
  require_non_negative("solid_fraction", solid_fraction);
  return dry_friction * coordination * solid_fraction / kPi;
}

Estimate rumpf_cohesion(const Estimate& dry_friction, const Estimate& coordination,
                        const Estimate& solid_fraction) {
  const double value = rumpf_cohesion(dry_friction.value, coordination.value, solid_fraction.value);
  // A product: relative variances add (first order, independent inputs). Written with absolute
  // partial derivatives so that a zero factor is handled.
  const double d_mu = coordination.value * solid_fraction.value / kPi;
  const double d_z = dry_friction.value * solid_fraction.value / kPi;
  const double d_phi = dry_friction.value * coordination.value / kPi;
  const double variance = std::pow(d_mu * dry_friction.standard_error, 2) +
                          std::pow(d_z * coordination.standard_error, 2) +
                          std::pow(d_phi * solid_fraction.standard_error, 2);
  return {value, std::sqrt(variance)};
}

double wet_friction_prediction(double dry_friction, double coordination, double solid_fraction,
                               double reduced_pressure) {
  require_positive("reduced_pressure", reduced_pressure);
  return dry_friction +
         rumpf_cohesion(dry_friction, coordination, solid_fraction) / reduced_pressure;
}

Estimate wet_friction_prediction(const Estimate& dry_friction, const Estimate& coordination,
                                 const Estimate& solid_fraction, double reduced_pressure) {
  require_positive("reduced_pressure", reduced_pressure);
  const double value = wet_friction_prediction(dry_friction.value, coordination.value,
                                               solid_fraction.value, reduced_pressure);
  const double boost = coordination.value * solid_fraction.value / (kPi * reduced_pressure);
  const double d_mu = 1.0 + boost;
  const double d_z = dry_friction.value * solid_fraction.value / (kPi * reduced_pressure);
  const double d_phi = dry_friction.value * coordination.value / (kPi * reduced_pressure);
  const double variance = std::pow(d_mu * dry_friction.standard_error, 2) +
                          std::pow(d_z * coordination.standard_error, 2) +
                          std::pow(d_phi * solid_fraction.standard_error, 2);
  return {value, std::sqrt(variance)};
}

}  // namespace meniscus::rheology
