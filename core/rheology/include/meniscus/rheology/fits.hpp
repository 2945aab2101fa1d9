#pragma once
// Constitutive analysis (physics.md section 7): mu(I) and phi(I) laws, Mohr-Coulomb cohesion of
// the quasistatic friction, Rumpf's estimate of that cohesion and the effective-stress prediction
// of the wet friction (Eq. 9-11 of Badetti et al. 2018).
//
// Every fit takes points (x, y, optional y error; errors for all points or none), returns each
// parameter with its standard uncertainty (from the covariance of least_squares.hpp: the y errors,
// or the scatter when none are given) and keeps the full least-squares result (covariance,
// chi^2, degrees of freedom) in `details`. Nonlinear fits start from a scan of the nonlinear
// parameter with the linear ones solved exactly, so they need no initial guess.
#include <span>

#include "meniscus/rheology/least_squares.hpp"

namespace meniscus::rheology {

struct Estimate {
  double value = 0;
  double standard_error = 0;
};

// Coordination number the seed paper uses in Eq. 10-11.
inline constexpr double kPaperCoordination = 6.2;

// --- mu(I), Jop et al. (2006): mu = mu_0 + (mu_2 - mu_0) / (1 + I_0 / I).
double jop_friction(double inertial_number, double mu_0, double mu_2, double inertial_number_0);

struct JopFrictionFit {
  Estimate mu_0;
  Estimate mu_2;
  Estimate inertial_number_0;
  LeastSquaresResult details;  // parameters in the order mu_0, mu_2, I_0
  double operator()(double inertial_number) const;
};
// Points: x = I (> 0), y = mu_eff. Needs at least 3 points.
JopFrictionFit fit_jop_friction(std::span<const DataPoint> points);

// --- mu(I) power law: mu = mu_0 + c I^alpha.
double power_law_friction(double inertial_number, double mu_0, double coefficient, double exponent);

struct PowerLawFrictionFit {
  Estimate mu_0;
  Estimate coefficient;
  Estimate exponent;
  LeastSquaresResult details;  // parameters in the order mu_0, c, alpha
  double operator()(double inertial_number) const;
};
// Points: x = I (> 0), y = mu_eff. Needs at least 3 points.
PowerLawFrictionFit fit_power_law_friction(std::span<const DataPoint> points);

// --- phi(I) = phi_0 - c_phi I^beta.
double solid_fraction_law(double inertial_number, double phi_0, double coefficient,
                          double exponent);

struct SolidFractionFit {
  Estimate phi_0;
  Estimate coefficient;
  Estimate exponent;
  LeastSquaresResult details;  // parameters in the order phi_0, c_phi, beta
  double operator()(double inertial_number) const;
};
// Points: x = I (> 0), y = phi. Needs at least 3 points.
SolidFractionFit fit_solid_fraction(std::span<const DataPoint> points);

// --- Mohr-Coulomb (Eq. 9): quasistatic mu_0(P*) = mu_MC + C* / P*, linear in 1 / P*.
double mohr_coulomb_friction(double reduced_pressure, double mu_mc, double cohesion);

struct MohrCoulombFit {
  Estimate mu_mc;
  Estimate cohesion;           // C* = c d / (pi Gamma), dimensionless
  LeastSquaresResult details;  // parameters in the order mu_MC, C*
  double operator()(double reduced_pressure) const;
};
// Points: x = P* (> 0), y = quasistatic mu_0 at one liquid content. Needs at least 2 points;
// the paper finds the law holds for P* >= 2, so select the points before fitting.
MohrCoulombFit fit_mohr_coulomb(std::span<const DataPoint> points);

// --- Rumpf (Eq. 10): C* = mu_d Z phi / pi.
double rumpf_cohesion(double dry_friction, double coordination, double solid_fraction);
// First-order propagation of independent uncertainties.
Estimate rumpf_cohesion(const Estimate& dry_friction, const Estimate& coordination,
                        const Estimate& solid_fraction);

// --- Effective-stress prediction (Eq. 11): mu_w = mu_d(I) (1 + Z phi / (pi P*)),
// mu_d(I) the dry friction at the same I and phi the wet solid fraction at (I, P*).
double wet_friction_prediction(double dry_friction, double coordination, double solid_fraction,
                               double reduced_pressure);
Estimate wet_friction_prediction(const Estimate& dry_friction, const Estimate& coordination,
                                 const Estimate& solid_fraction, double reduced_pressure);

}  // namespace meniscus::rheology
