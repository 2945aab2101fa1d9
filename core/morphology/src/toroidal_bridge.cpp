#include "meniscus/morphology/toroidal_bridge.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "meniscus/common/constants.hpp"
#include "meniscus/common/error.hpp"

namespace meniscus::morphology {

namespace {

// Shapes before the meniscus exists (an open neck) count as no liquid, so that the bisection can
// start below the smallest bridge a gap allows.
double volume_or_zero(double radius_m, double gap_m, double beta, double contact_angle) {
  const double half_height = radius_m * (1 - std::cos(beta)) + gap_m / 2;
  const double r1 = half_height / std::cos(beta + contact_angle);
  const double r2 = radius_m * std::sin(beta) - r1 * (1 - std::sin(beta + contact_angle));
  if (r2 <= 0) return 0;
  return toroidal_meniscus(radius_m, gap_m, beta, contact_angle).volume_m3;
}

}  // namespace

ToroidalMeniscus toroidal_meniscus(double radius_m, double gap_m, double beta,
                                   double contact_angle) {
  if (!(radius_m > 0) || !(gap_m >= 0) || !(beta > 0) || !(contact_angle >= 0)) {
    throw InputError("bridge",
                     "needs a radius > 0, a gap >= 0, a half-filling angle > 0 and a "
                     "contact angle >= 0");
  }
  if (beta + contact_angle >= kPi / 2) {
    throw InputError("bridge",
                     "half-filling angle plus contact angle must stay below pi/2 "
                     "(pendular bridge)");
  }
  ToroidalMeniscus m;
  m.radius_m = radius_m;
  m.gap_m = gap_m;
  m.half_filling_angle = beta;
  m.contact_angle = contact_angle;
  const double tilt = beta + contact_angle;
  m.half_height_m = radius_m * (1 - std::cos(beta)) + gap_m / 2;
  m.meridian_radius_m = m.half_height_m / std::cos(tilt);
  m.neck_radius_m = radius_m * std::sin(beta) - m.meridian_radius_m * (1 - std::sin(tilt));
  if (m.neck_radius_m <= 0) {
    throw InputError("bridge", "the gap of " + std::to_string(gap_m) +
                                   " m is too wide for a bridge of half-filling angle " +
                                   std::to_string(beta) + " rad (its neck closes)");
  }
  // The solid of revolution of the profile rho(z) = a - sqrt(r1^2 - z^2), |z| <= zp, less the two
  // spherical caps of height R (1 - cos beta) inside it.
  const double r1 = m.meridian_radius_m;
  const double a = r1 + m.neck_radius_m;
  const double zp = m.half_height_m;
  const double root = r1 * std::sin(tilt);  // sqrt(r1^2 - zp^2)
  const double arc = kPi / 2 - tilt;        // asin(zp / r1)
  const double revolved =
      2 * kPi * ((a * a + r1 * r1) * zp - zp * zp * zp / 3 - a * (zp * root + r1 * r1 * arc));
  const double cap_height = radius_m * (1 - std::cos(beta));
  const double cap = kPi * cap_height * cap_height * (3 * radius_m - cap_height) / 3;
  m.volume_m3 = revolved - 2 * cap;
  return m;
}

double profile_radius(const ToroidalMeniscus& meniscus, double z_m) {
  const double r1 = meniscus.meridian_radius_m;
  return meniscus.neck_radius_m + r1 - std::sqrt(std::max(0.0, r1 * r1 - z_m * z_m));
}

double half_filling_angle(double volume_m3, double radius_m, double gap_m, double contact_angle) {
  if (!(volume_m3 > 0)) throw InputError("bridge", "volume must be > 0");
  double low = 0;
  double high = kPi / 2 - contact_angle - 1e-9;
  if (!(high > 0)) throw InputError("bridge", "contact angle must stay below pi/2");
  if (volume_or_zero(radius_m, gap_m, high, contact_angle) < volume_m3) {
    throw InputError("bridge",
                     "a volume of " + std::to_string(volume_m3) +
                         " m^3 is more than a pendular bridge between spheres of radius " +
                         std::to_string(radius_m) + " m holds");
  }
  while (high - low > 1e-12) {
    const double middle = (low + high) / 2;
    if (middle <= low || middle >= high) break;
    (volume_or_zero(radius_m, gap_m, middle, contact_angle) < volume_m3 ? low : high) = middle;
  }
  return (low + high) / 2;
}

std::pair<double, double> half_filling_angles(double volume_m3, double radius_i_m,
                                              double radius_j_m, double gap_m,
                                              double contact_angle) {
  const double equivalent = 2 * radius_i_m * radius_j_m / (radius_i_m + radius_j_m);
  const double beta = half_filling_angle(volume_m3, equivalent, gap_m, contact_angle);
  const double neck = equivalent * std::sin(beta);
  return {std::asin(std::min(1.0, neck / radius_i_m)), std::asin(std::min(1.0, neck / radius_j_m))};
}

}  // namespace meniscus::morphology
