#include "meniscus/twin/law_interpolation.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace meniscus::twin {
namespace {

bool finite(const Estimate& e) {
  return std::isfinite(e.value) && std::isfinite(e.standard_error);
}

// sqrt(g^T C g): first-order propagation of the fit's covariance to one prediction.
double propagated_error(const Eigen::VectorXd& gradient, const Eigen::MatrixXd& covariance) {
  // Plain loops: the sizes are 3, and GCC 12 warns spuriously on Eigen's vectorised product.
  double variance = 0;
  for (Eigen::Index r = 0; r < gradient.size(); ++r)
    for (Eigen::Index c = 0; c < gradient.size(); ++c)
      variance += gradient[r] * covariance(r, c) * gradient[c];
  // NaN (a parameter the points do not determine) stays NaN: the fit is then not trusted.
  if (std::isnan(variance)) return variance;
  return std::sqrt(std::max(0.0, variance));
}

// Fit errors only from points that all carry one (least_squares refuses a mix or zeros).
std::vector<rheology::DataPoint> law_points(std::span<const SteadyPoint> simulations,
                                            bool friction) {
  std::vector<rheology::DataPoint> points;
  bool all_errors = true;
  for (const auto& s : simulations) {
    const Estimate& y = friction ? s.mu_eff : s.solid_fraction;
    points.push_back({s.inertial_number, y.value, y.standard_error});
    all_errors = all_errors && std::isfinite(y.standard_error) && y.standard_error > 0;
  }
  if (!all_errors)
    for (auto& p : points) p.y_error.reset();
  return points;
}

std::optional<Estimate> fitted_friction(std::span<const SteadyPoint> simulations, double i) {
  try {
    const auto fit = rheology::fit_jop_friction(law_points(simulations, true));
    if (!fit.details.converged) return std::nullopt;
    const Eigen::VectorXd& p = fit.details.parameters;  // mu_0, mu_2, I_0
    const double f = i / (i + p[2]);
    Eigen::VectorXd g(3);
    g << 1.0 - f, f, -(p[1] - p[0]) * f / (i + p[2]);
    return Estimate{fit(i), propagated_error(g, fit.details.covariance)};
  } catch (const std::exception&) {
    return std::nullopt;  // too few distinct points or a degenerate fit: fall back
  }
}

std::optional<Estimate> fitted_solid_fraction(std::span<const SteadyPoint> simulations, double i) {
  try {
    const auto fit = rheology::fit_solid_fraction(law_points(simulations, false));
    if (!fit.details.converged) return std::nullopt;
    const Eigen::VectorXd& p = fit.details.parameters;  // phi_0, c_phi, beta
    const double power = std::pow(i, p[2]);
    Eigen::VectorXd g(3);
    g << 1.0, -power, -p[1] * power * std::log(i);
    return Estimate{fit(i), propagated_error(g, fit.details.covariance)};
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

Estimate log_linear(const Estimate& below, double i_below, const Estimate& above, double i_above,
                    double i) {
  const double t = std::log(i / i_below) / std::log(i_above / i_below);
  return {(1 - t) * below.value + t * above.value,
          std::hypot((1 - t) * below.standard_error, t * above.standard_error)};
}

// A fitted value must lie near the bracketing simulations; a law that wanders off between them
// (too few or too noisy points) is not trusted.
bool plausible(const Estimate& fitted, const Estimate& below, const Estimate& above) {
  const double low = std::min(below.value, above.value);
  const double high = std::max(below.value, above.value);
  const double slack =
      3 * std::max(below.standard_error, above.standard_error) + 0.1 * (high - low);
  return finite(fitted) && fitted.value >= low - slack && fitted.value <= high + slack;
}

}  // namespace

std::optional<InterpolatedState> interpolate_in_inertial_number(
    std::span<const SteadyPoint> simulations, double inertial_number, double max_bracket_ratio) {
  if (!(inertial_number > 0)) return std::nullopt;
  const SteadyPoint* below = nullptr;
  const SteadyPoint* above = nullptr;
  for (const auto& s : simulations) {
    if (!(s.inertial_number > 0)) continue;
    if (s.inertial_number < inertial_number &&
        (below == nullptr || s.inertial_number > below->inertial_number))
      below = &s;
    if (s.inertial_number > inertial_number &&
        (above == nullptr || s.inertial_number < above->inertial_number))
      above = &s;
  }
  if (below == nullptr || above == nullptr) return std::nullopt;
  if (inertial_number / below->inertial_number > max_bracket_ratio ||
      above->inertial_number / inertial_number > max_bracket_ratio)
    return std::nullopt;

  const auto friction = fitted_friction(simulations, inertial_number);
  const auto solid_fraction = fitted_solid_fraction(simulations, inertial_number);
  if (friction && solid_fraction && plausible(*friction, below->mu_eff, above->mu_eff) &&
      plausible(*solid_fraction, below->solid_fraction, above->solid_fraction)) {
    return InterpolatedState{*friction, *solid_fraction, "fitted laws"};
  }
  return InterpolatedState{
      log_linear(below->mu_eff, below->inertial_number, above->mu_eff, above->inertial_number,
                 inertial_number),
      log_linear(below->solid_fraction, below->inertial_number, above->solid_fraction,
                 above->inertial_number, inertial_number),
      "log-linear"};
}

}  // namespace meniscus::twin
