// mu(I) and phi(I) fits: Jop's form, the power law, and the solid fraction law.
#include <algorithm>
#include <cmath>
#include <limits>

#include "fit_support.hpp"
#include "meniscus/rheology/fits.hpp"

namespace meniscus::rheology {
namespace {

using detail::fit_of;
using detail::require_fit_points;

// Values log-spaced over [low, high], for scanning a nonlinear parameter.
std::vector<double> log_grid(double low, double high, int count) {
  std::vector<double> grid(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k)
    grid[static_cast<std::size_t>(k)] =
        low * std::pow(high / low, static_cast<double>(k) / static_cast<double>(count - 1));
  return grid;
}

// For each value of the nonlinear parameter, solve the linear ones exactly; keep the best.
// Returns (linear parameters..., nonlinear parameter).
template <typename BasisForValue>
Eigen::VectorXd scan_start(std::span<const DataPoint> points, const std::vector<double>& grid,
                           BasisForValue basis_for_value) {
  double best_chi_square = std::numeric_limits<double>::infinity();
  Eigen::VectorXd best;
  for (double value : grid) {
    const LeastSquaresResult linear = fit_linear(points, basis_for_value(value));
    if (linear.chi_square < best_chi_square) {
      best_chi_square = linear.chi_square;
      best.resize(linear.parameters.size() + 1);
      best << linear.parameters, value;
    }
  }
  return best;
}

std::pair<double, double> x_range(std::span<const DataPoint> points) {
  const auto [low, high] =
      std::minmax_element(points.begin(), points.end(),
                          [](const DataPoint& a, const DataPoint& b) { return a.x < b.x; });
  return {low->x, high->x};
}

// Exponents of I in the granular laws are of order 0.1..2; scan a generous range.
const std::vector<double>& exponent_grid() {
  static const std::vector<double> grid = log_grid(0.02, 5.0, 121);
  return grid;
}

// A law y = a + sign c x^e (the mu(I) power law with sign +1, the phi(I) law with -1), fitted
// from a scan of the exponent e with a and c solved exactly. Parameters in the order a, c, e.
LeastSquaresResult fit_power_term_law(std::span<const DataPoint> points,
                                      double (*law)(double, double, double, double), double sign) {
  Model model;
  model.value = [law](double i, const Eigen::VectorXd& p) { return law(i, p[0], p[1], p[2]); };
  model.gradient = [sign](double i, const Eigen::VectorXd& p) {
    const double power = std::pow(i, p[2]);
    Eigen::VectorXd g(3);
    g << 1.0, sign * power, sign * p[1] * power * std::log(i);
    return g;
  };
  const Eigen::VectorXd start = scan_start(points, exponent_grid(), [sign](double exponent) {
    return std::vector<std::function<double(double)>>{
        [](double) { return 1.0; },
        [sign, exponent](double i) { return sign * std::pow(i, exponent); }};
  });
  return fit_least_squares(points, model, start);
}

}  // namespace

double jop_friction(double inertial_number, double mu_0, double mu_2, double inertial_number_0) {
  return mu_0 + (mu_2 - mu_0) / (1.0 + inertial_number_0 / inertial_number);
}

double JopFrictionFit::operator()(double inertial_number) const {
  return jop_friction(inertial_number, mu_0.value, mu_2.value, inertial_number_0.value);
}

JopFrictionFit fit_jop_friction(std::span<const DataPoint> points) {
  require_fit_points(points, "inertial number", 3, "mu_0, mu_2, I_0");
  // Written with the weight f = I / (I + I_0) so that the model is finite for any I_0 > -I.
  Model model;
  model.value = [](double i, const Eigen::VectorXd& p) {
    const double f = i / (i + p[2]);
    return p[0] + (p[1] - p[0]) * f;
  };
  model.gradient = [](double i, const Eigen::VectorXd& p) {
    const double f = i / (i + p[2]);
    Eigen::VectorXd g(3);
    g << 1.0 - f, f, -(p[1] - p[0]) * f / (i + p[2]);
    return g;
  };
  const auto [low, high] = x_range(points);
  // I_0 is scanned two decades beyond the data on either side.
  const Eigen::VectorXd start =
      scan_start(points, log_grid(low / 100.0, high * 100.0, 121), [](double i0) {
        return std::vector<std::function<double(double)>>{[i0](double i) { return i0 / (i + i0); },
                                                          [i0](double i) { return i / (i + i0); }};
      });
  return fit_of<JopFrictionFit>(fit_least_squares(points, model, start), &JopFrictionFit::mu_0,
                                &JopFrictionFit::mu_2, &JopFrictionFit::inertial_number_0);
}

double power_law_friction(double inertial_number, double mu_0, double coefficient,
                          double exponent) {
  return mu_0 + coefficient * std::pow(inertial_number, exponent);
}

double PowerLawFrictionFit::operator()(double inertial_number) const {
  return power_law_friction(inertial_number, mu_0.value, coefficient.value, exponent.value);
}

PowerLawFrictionFit fit_power_law_friction(std::span<const DataPoint> points) {
  require_fit_points(points, "inertial number", 3, "mu_0, c, alpha");
  return fit_of<PowerLawFrictionFit>(fit_power_term_law(points, power_law_friction, 1.0),
                                     &PowerLawFrictionFit::mu_0, &PowerLawFrictionFit::coefficient,
                                     &PowerLawFrictionFit::exponent);
}

double solid_fraction_law(double inertial_number, double phi_0, double coefficient,
                          double exponent) {
  return phi_0 - coefficient * std::pow(inertial_number, exponent);
}

double SolidFractionFit::operator()(double inertial_number) const {
  return solid_fraction_law(inertial_number, phi_0.value, coefficient.value, exponent.value);
}

SolidFractionFit fit_solid_fraction(std::span<const DataPoint> points) {
  require_fit_points(points, "inertial number", 3, "phi_0, c, beta");
  return fit_of<SolidFractionFit>(fit_power_term_law(points, solid_fraction_law, -1.0),
                                  &SolidFractionFit::phi_0, &SolidFractionFit::coefficient,
                                  &SolidFractionFit::exponent);
}

}  // namespace meniscus::rheology
