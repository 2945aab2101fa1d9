// Student's t: tabulated quantiles (any statistics table, e.g. Abramowitz & Stegun 26.7) and the
// Gaussian limit.
#include <gtest/gtest.h>

#include <cmath>

#include "meniscus/rheology/student_t.hpp"

namespace meniscus::rheology {
namespace {

TEST(StudentT, TwoSidedTailAtTabulatedQuantiles) {
  // Two-sided 5 %: t = 12.706 (1 dof), 2.365 (7), 2.228 (10); 1 %: 3.169 (10). Table values are
  // rounded to 3 decimals, hence the 1e-4 tolerance on the tail.
  EXPECT_NEAR(student_t_two_sided_tail(12.706, 1.0), 0.05, 1e-4);
  EXPECT_NEAR(student_t_two_sided_tail(2.365, 7.0), 0.05, 1e-4);
  EXPECT_NEAR(student_t_two_sided_tail(2.228, 10.0), 0.05, 1e-4);
  EXPECT_NEAR(student_t_two_sided_tail(3.169, 10.0), 0.01, 1e-4);
  // One dof is the Cauchy distribution: P(|T| > t) = 1 - 2 atan(t) / pi, exactly.
  EXPECT_NEAR(student_t_two_sided_tail(3.0, 1.0), 1.0 - 2.0 * std::atan(3.0) / M_PI, 1e-13);
  // Two dof: P(|T| > t) = 1 - t / sqrt(2 + t^2), exactly.
  EXPECT_NEAR(student_t_two_sided_tail(1.5, 2.0), 1.0 - 1.5 / std::sqrt(2.0 + 2.25), 1e-13);
  EXPECT_DOUBLE_EQ(student_t_two_sided_tail(0.0, 5.0), 1.0);
}

TEST(StudentT, GaussianEquivalentThreshold) {
  // 1.95996 sigma is two-sided 5 %: its t-equivalent at 7 dof is the tabulated 2.3646.
  EXPECT_NEAR(student_t_equivalent_of_gaussian_sigma(1.959964, 7.0), 2.3646, 2e-4);
  // Cauchy: the 2-sigma tail 0.0455 gives t = tan(pi (1 - 0.0455) / 2).
  const double tail = std::erfc(2.0 / std::sqrt(2.0));
  EXPECT_NEAR(student_t_equivalent_of_gaussian_sigma(2.0, 1.0), std::tan(M_PI * (1 - tail) / 2),
              1e-8);
  // Many degrees of freedom: the Gaussian value itself (difference ~ 1 / dof).
  EXPECT_NEAR(student_t_equivalent_of_gaussian_sigma(2.0, 1e6), 2.0, 1e-5);
}

}  // namespace
}  // namespace meniscus::rheology
