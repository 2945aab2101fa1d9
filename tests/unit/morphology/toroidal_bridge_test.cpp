// The toroidal bridge: its closed-form volume against a direct quadrature of the same shape, the
// small-angle limit of the literature, and the inversion volume -> half-filling angle.
#include "meniscus/morphology/toroidal_bridge.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "meniscus/common/constants.hpp"
#include "meniscus/common/error.hpp"

namespace meniscus::morphology {
namespace {

constexpr double kDegree = kPi / 180;

// The liquid's volume by Simpson's rule over z: the disc under the profile less the sphere's
// section, which exists where z lies within the sphere (centre at R + h/2 from the mid-plane).
double quadrature_volume(const ToroidalMeniscus& m) {
  const int n = 20000;
  const double zp = m.half_height_m;
  const double centre = m.radius_m + m.gap_m / 2;
  double sum = 0;
  for (int k = 0; k <= n; ++k) {
    const double z = zp * k / n;
    const double rho = profile_radius(m, z);
    const double below = m.radius_m * m.radius_m - (centre - z) * (centre - z);
    const double area = kPi * (rho * rho - std::max(0.0, below));
    const double weight = (k == 0 || k == n) ? 1 : (k % 2 == 1 ? 4 : 2);
    sum += weight * area;
  }
  return 2 * sum * (zp / n) / 3;  // both halves
}

TEST(ToroidalBridge, ClosedFormVolumeMatchesQuadrature) {
  for (const double gap : {0.0, 0.01, 0.05}) {
    for (const double theta : {0.0, 20 * kDegree}) {
      for (const double beta : {10 * kDegree, 25 * kDegree, 45 * kDegree}) {
        SCOPED_TRACE(::testing::Message()
                     << "gap " << gap << " theta " << theta << " beta " << beta);
        const ToroidalMeniscus m = toroidal_meniscus(1.0, gap, beta, theta);
        EXPECT_NEAR(m.volume_m3, quadrature_volume(m), 1e-9 * (1 + m.volume_m3));
        EXPECT_GT(m.volume_m3, 0);
        // The profile meets the sphere at the contact line, R sin(beta) from the axis.
        EXPECT_NEAR(profile_radius(m, m.half_height_m), std::sin(beta), 1e-12);
      }
    }
  }
}

// Touching spheres, perfect wetting, small beta: V -> (pi / 2) R^3 beta^4 (Willett, Adams,
// Johnson & Seville, Langmuir 16, 9396, 2000, the small-angle limit of the toroidal bridge; also
// Pietsch & Rumpf 1967). The next term is of relative order beta, so the tolerance is 2 beta.
TEST(ToroidalBridge, SmallBridgesBetweenTouchingSpheresFollowTheQuarticLaw) {
  for (const double beta : {0.02, 0.05, 0.1}) {
    const double r = 0.25e-3;
    const double limit = kPi / 2 * r * r * r * std::pow(beta, 4);
    const double volume = toroidal_meniscus(r, 0, beta, 0).volume_m3;
    EXPECT_NEAR(volume / limit, 1.0, 2 * beta) << "beta " << beta;
  }
}

TEST(ToroidalBridge, HalfFillingAngleInvertsTheVolume) {
  for (const double gap : {0.0, 0.02}) {
    for (const double theta : {0.0, 30 * kDegree}) {
      for (const double beta : {8 * kDegree, 20 * kDegree, 40 * kDegree}) {
        const double volume = toroidal_meniscus(0.5, gap, beta, theta).volume_m3;
        EXPECT_NEAR(half_filling_angle(volume, 0.5, gap, theta), beta, 1e-9);
      }
    }
  }
}

TEST(ToroidalBridge, TheVolumeGrowsWithTheAngle) {
  double previous = 0;
  for (int degrees = 2; degrees < 90; degrees += 4) {
    const double volume = toroidal_meniscus(1, 0, degrees * kDegree, 0).volume_m3;
    EXPECT_GT(volume, previous) << degrees;
    previous = volume;
  }
}

TEST(ToroidalBridge, UnequalGrainsShareTheNeck) {
  const double volume = toroidal_meniscus(1.0, 0, 20 * kDegree, 0).volume_m3;
  const auto [equal_i, equal_j] = half_filling_angles(volume, 1.0, 1.0, 0, 0);
  EXPECT_NEAR(equal_i, 20 * kDegree, 1e-9);
  EXPECT_NEAR(equal_j, 20 * kDegree, 1e-9);
  const auto [small, large] = half_filling_angles(volume, 0.8, 1.25, 0, 0);
  EXPECT_GT(small, large);  // the same neck covers more of the smaller grain
  EXPECT_NEAR(0.8 * std::sin(small), 1.25 * std::sin(large), 1e-12);
}

TEST(ToroidalBridge, ImpossibleBridgesAreRefused) {
  EXPECT_THROW(toroidal_meniscus(1, 0, 60 * kDegree, 40 * kDegree), InputError);  // > pi/2
  EXPECT_THROW(toroidal_meniscus(1, 1.0, 2 * kDegree, 0), InputError);            // the neck closes
  EXPECT_THROW(half_filling_angle(-1.0, 1, 0, 0), InputError);
}

}  // namespace
}  // namespace meniscus::morphology
