#pragma once
// The simulated mu_eff and phi at an inertial number between simulated ones, at one P*:
// the fitted laws of physics.md section 7 (Jop mu(I), phi(I) = phi_0 - c I^beta) when at least
// three simulations determine them, otherwise log-linear between the two neighbours.
#include <optional>
#include <span>
#include <string>

#include "meniscus/twin/steady_point.hpp"

namespace meniscus::twin {

struct InterpolatedState {
  Estimate mu_eff;
  Estimate solid_fraction;
  std::string method;  // "fitted laws" or "log-linear"
};

// `simulations` all at one P* (and material). nullopt unless some lie strictly below and some
// strictly above `inertial_number`, the nearest of each within `max_bracket_ratio` of it.
// The uncertainty of a fitted value is the fit's covariance propagated to that I.
std::optional<InterpolatedState> interpolate_in_inertial_number(
    std::span<const SteadyPoint> simulations, double inertial_number,
    double max_bracket_ratio = 10.0);

}  // namespace meniscus::twin
