#include "meniscus/rheology/student_t.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "argument_checks.hpp"

namespace meniscus::rheology {
namespace {

// ln Gamma(x) for x > 0 by upward recurrence and the Stirling series; std::lgamma writes the
// global signgam, which is a data race when several threads analyse runs at once.
double log_gamma(double x) {
  double shift = 0.0;
  while (x < 15.0) {
    shift += std::log(x);
    x += 1.0;
  }
  const double inv = 1.0 / x;
  const double inv2 = inv * inv;
  const double series =
      inv * (1.0 / 12.0 -
             inv2 * (1.0 / 360.0 - inv2 * (1.0 / 1260.0 - inv2 * (1.0 / 1680.0 - inv2 / 1188.0))));
  return (x - 0.5) * std::log(x) - x + 0.5 * std::log(2.0 * std::numbers::pi) + series - shift;
}

// Continued fraction of the incomplete beta function (modified Lentz).
double beta_continued_fraction(double a, double b, double x) {
  constexpr double tiny = 1e-300;
  constexpr double epsilon = 1e-16;
  double c = 1.0;
  double d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::abs(d) < tiny) d = tiny;
  d = 1.0 / d;
  double result = d;
  for (int m = 1; m <= 10000; ++m) {
    const double even = m * (b - m) * x / ((a + 2.0 * m - 1.0) * (a + 2.0 * m));
    d = 1.0 + even * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1.0 + even / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    result *= d * c;
    const double odd = -(a + m) * (a + b + m) * x / ((a + 2.0 * m) * (a + 2.0 * m + 1.0));
    d = 1.0 + odd * d;
    if (std::abs(d) < tiny) d = tiny;
    c = 1.0 + odd / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double delta = d * c;
    result *= delta;
    if (std::abs(delta - 1.0) < epsilon) break;
  }
  return result;
}

// Regularized incomplete beta I_x(a, b).
double regularized_incomplete_beta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double log_front =
      log_gamma(a + b) - log_gamma(a) - log_gamma(b) + a * std::log(x) + b * std::log1p(-x);
  const double front = std::exp(log_front);
  if (x < (a + 1.0) / (a + b + 2.0)) return front * beta_continued_fraction(a, b, x) / a;
  return 1.0 - front * beta_continued_fraction(b, a, 1.0 - x) / b;
}

}  // namespace

double student_t_two_sided_tail(double t, double degrees_of_freedom) {
  detail::require_positive("degrees_of_freedom", degrees_of_freedom);
  if (std::isnan(t)) throw InputError("t", "must not be NaN");
  const double nu = degrees_of_freedom;
  return regularized_incomplete_beta(0.5 * nu, 0.5, nu / (nu + t * t));
}

double student_t_equivalent_of_gaussian_sigma(double gaussian_sigma, double degrees_of_freedom) {
  detail::require_positive("gaussian_sigma", gaussian_sigma);
  detail::require_positive("degrees_of_freedom", degrees_of_freedom);
  const double tail = std::erfc(gaussian_sigma / std::sqrt(2.0));
  // The t threshold is above the Gaussian one; bracket it and bisect (the tail is monotone in t).
  double low = gaussian_sigma;
  double high = gaussian_sigma;
  while (student_t_two_sided_tail(high, degrees_of_freedom) > tail) {
    high *= 2.0;
    if (!std::isfinite(high)) return std::numeric_limits<double>::infinity();
  }
  for (int i = 0; i < 200 && high - low > 1e-13 * high; ++i) {
    const double middle = 0.5 * (low + high);
    if (student_t_two_sided_tail(middle, degrees_of_freedom) > tail)
      low = middle;
    else
      high = middle;
  }
  return 0.5 * (low + high);
}

}  // namespace meniscus::rheology
