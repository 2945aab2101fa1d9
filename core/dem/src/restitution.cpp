#include "meniscus/dem/restitution.hpp"

#include <cmath>
#include <stdexcept>

namespace meniscus::dem {
namespace {

// Dimensionless head-on collision: x'' = -x^(3/2) - 2 zeta sqrt(3/2) x^(1/4) x', x(0) = 0,
// x'(0) = 1 (lengths and times scaled so the Hertz force is x^(3/2) and m* = 1; k_n = 3/2 x^(1/2)).
// Returns -x'(t_end) at the moment the overlap closes again.
double collide(double zeta) {
  const double c = 2.0 * zeta * std::sqrt(1.5);
  auto accel = [c](double x, double v) {
    const double xp = x > 0 ? x : 0.0;
    return -xp * std::sqrt(xp) - c * std::sqrt(std::sqrt(xp)) * v;
  };
  const double h = 2e-4;  // RK4 step; the undamped collision lasts ~3.2 time units
  double x = 0, v = 1;
  for (int step = 0; step < 10'000'000; ++step) {
    const double k1x = v, k1v = accel(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = accel(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = accel(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = accel(x + h * k3x, v + h * k3v);
    const double xn = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double vn = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (xn <= 0 && step > 0) {
      // Linear interpolation to the crossing x = 0; v is smooth there.
      const double s = x / (x - xn);
      return -(v + s * (vn - v));
    }
    x = xn;
    v = vn;
  }
  return 0.0;  // overdamped: the grains never separate with a finite velocity
}

}  // namespace

double hertz_restitution(double damping_ratio) {
  if (!(damping_ratio >= 0)) throw std::invalid_argument("damping ratio must be >= 0");
  if (damping_ratio == 0) return 1.0;
  return collide(damping_ratio);
}

double hertz_damping_ratio(double restitution) {
  if (!(restitution > 0 && restitution <= 1))
    throw std::invalid_argument("restitution must be in (0, 1]");
  if (restitution == 1) return 0.0;
  // e(zeta) decreases monotonically; bracket then bisect.
  double lo = 0, hi = 0.1;
  while (hertz_restitution(hi) > restitution) {
    lo = hi;
    hi *= 2;
    if (hi > 100) throw std::invalid_argument("restitution too small for a Hertz contact");
  }
  for (int it = 0; it < 60 && hi - lo > 1e-12 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (hertz_restitution(mid) > restitution ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace meniscus::dem
