// Weighted least squares against closed forms (the straight line of Numerical Recipes 15.2),
// exact recovery without noise, the covariance scaling without errors, and Monte Carlo coverage.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "meniscus/common/error.hpp"
#include "meniscus/rheology/least_squares.hpp"
#include "support/input_error.hpp"

namespace meniscus::rheology {
namespace {

using test_support::field_of_error;

// y = p0 + p1 x, with the numerical gradient (no gradient given).
Model line_model() {
  Model model;
  model.value = [](double x, const Eigen::VectorXd& p) { return p[0] + p[1] * x; };
  return model;
}

// y = a exp(-b x) with its gradient.
Model decay_model() {
  Model model;
  model.value = [](double x, const Eigen::VectorXd& p) { return p[0] * std::exp(-p[1] * x); };
  model.gradient = [](double x, const Eigen::VectorXd& p) {
    Eigen::VectorXd g(2);
    g << std::exp(-p[1] * x), -x * p[0] * std::exp(-p[1] * x);
    return g;
  };
  return model;
}

std::vector<DataPoint> line_points_with_errors() {
  // Arbitrary, unequal errors so that the weighting matters.
  return {{0.0, 1.1, 0.1}, {1.0, 2.9, 0.2}, {2.0, 5.2, 0.1},
          {3.0, 6.8, 0.3}, {4.0, 9.3, 0.2}, {5.0, 10.9, 0.15}};
}

TEST(LeastSquares, StraightLineMatchesClosedForm) {
  // a = (Sxx Sy - Sx Sxy) / D, b = (S Sxy - Sx Sy) / D, var a = Sxx / D, var b = S / D,
  // cov(a, b) = -Sx / D, D = S Sxx - Sx^2 (sums weighted by 1 / sigma^2).
  const auto points = line_points_with_errors();
  double s = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const auto& p : points) {
    const double w = 1.0 / (*p.y_error * *p.y_error);
    s += w;
    sx += w * p.x;
    sy += w * p.y;
    sxx += w * p.x * p.x;
    sxy += w * p.x * p.y;
  }
  const double d = s * sxx - sx * sx;
  const double a = (sxx * sy - sx * sxy) / d;
  const double b = (s * sxy - sx * sy) / d;
  double chi_square = 0;
  for (const auto& p : points) chi_square += std::pow((p.y - a - b * p.x) / *p.y_error, 2);

  const LeastSquaresResult linear =
      fit_linear(points, {[](double) { return 1.0; }, [](double x) { return x; }});
  const LeastSquaresResult iterative =
      fit_least_squares(points, line_model(), Eigen::Vector2d(0.0, 0.0));
  for (const LeastSquaresResult* fit : {&linear, &iterative}) {
    EXPECT_TRUE(fit->converged);
    EXPECT_TRUE(fit->errors_given);
    EXPECT_NEAR(fit->parameters[0], a, 1e-10 * std::abs(a));
    EXPECT_NEAR(fit->parameters[1], b, 1e-10 * std::abs(b));
    EXPECT_NEAR(fit->covariance(0, 0), sxx / d, 1e-9 * sxx / d);
    EXPECT_NEAR(fit->covariance(1, 1), s / d, 1e-9 * s / d);
    EXPECT_NEAR(fit->covariance(0, 1), -sx / d, 1e-9 * sx / d);
    EXPECT_NEAR(fit->standard_errors[1], std::sqrt(s / d), 1e-9 * std::sqrt(s / d));
    EXPECT_NEAR(fit->chi_square, chi_square, 1e-9 * chi_square);
    EXPECT_EQ(fit->degrees_of_freedom, 4u);
    EXPECT_NEAR(fit->reduced_chi_square, chi_square / 4.0, 1e-9 * chi_square);
  }
}

TEST(LeastSquares, WithoutErrorsTheScatterSetsTheCovariance) {
  // Equal errors s versus no errors: same parameters, and the unweighted covariance is the
  // weighted one times the reduced chi^2 of the weighted fit (an identity).
  auto with_errors = line_points_with_errors();
  std::vector<DataPoint> without_errors;
  for (auto& p : with_errors) {
    p.y_error = 0.25;
    without_errors.push_back({p.x, p.y, std::nullopt});
  }
  const auto basis = std::vector<std::function<double(double)>>{[](double) { return 1.0; },
                                                                [](double x) { return x; }};
  const LeastSquaresResult weighted = fit_linear(with_errors, basis);
  const LeastSquaresResult plain = fit_linear(without_errors, basis);
  EXPECT_FALSE(plain.errors_given);
  for (int j = 0; j < 2; ++j) {
    EXPECT_NEAR(plain.parameters[j], weighted.parameters[j], 1e-12);
    EXPECT_NEAR(plain.standard_errors[j],
                weighted.standard_errors[j] * std::sqrt(weighted.reduced_chi_square), 1e-12);
  }
  // Unweighted chi^2 is the plain residual sum of squares.
  EXPECT_NEAR(plain.chi_square, weighted.chi_square * 0.25 * 0.25, 1e-12);
}

TEST(LeastSquares, NonlinearDecayRecoveredExactlyFromAPoorStart) {
  // Noise-free y = 2.5 exp(-0.7 x): the minimum has chi^2 = 0 at the generating parameters.
  std::vector<DataPoint> points;
  for (int i = 0; i < 12; ++i) {
    const double x = 0.5 * i;
    points.push_back({x, 2.5 * std::exp(-0.7 * x), std::nullopt});
  }
  const LeastSquaresResult fit = fit_least_squares(points, decay_model(), Eigen::Vector2d(1, 3));
  EXPECT_TRUE(fit.converged);
  EXPECT_NEAR(fit.parameters[0], 2.5, 1e-10);
  EXPECT_NEAR(fit.parameters[1], 0.7, 1e-10);
  EXPECT_LT(fit.chi_square, 1e-20);
}

TEST(LeastSquares, CovarianceHasTheRightCoverage) {
  // 400 noisy realisations of the decay with known errors: the pulls (p - truth) / sigma_p must
  // have mean 0 and sd 1 (sd estimated to +-3.5 %; the model is mildly nonlinear, so 15 % band),
  // and the mean reduced chi^2 must be 1 (spread sqrt(2/10)/sqrt(400) = 2 %: 10 % band).
  constexpr int realisations = 400;
  std::mt19937_64 rng(99);
  double pull_sum[2] = {0, 0};
  double pull_squares[2] = {0, 0};
  double reduced_chi_square_sum = 0;
  for (int k = 0; k < realisations; ++k) {
    std::vector<DataPoint> points;
    for (int i = 0; i < 12; ++i) {
      const double x = 0.5 * i;
      const double error = 0.02 + 0.01 * (i % 3);
      std::normal_distribution<double> noise(0.0, error);
      points.push_back({x, 2.5 * std::exp(-0.7 * x) + noise(rng), error});
    }
    const LeastSquaresResult fit =
        fit_least_squares(points, decay_model(), Eigen::Vector2d(2.0, 1.0));
    ASSERT_TRUE(fit.converged);
    const double truth[2] = {2.5, 0.7};
    for (int j = 0; j < 2; ++j) {
      const double pull = (fit.parameters[j] - truth[j]) / fit.standard_errors[j];
      pull_sum[j] += pull;
      pull_squares[j] += pull * pull;
    }
    reduced_chi_square_sum += fit.reduced_chi_square;
  }
  for (int j = 0; j < 2; ++j) {
    const double mean = pull_sum[j] / realisations;
    EXPECT_NEAR(mean, 0.0, 0.2) << "parameter " << j;
    EXPECT_NEAR(std::sqrt(pull_squares[j] / realisations - mean * mean), 1.0, 0.15)
        << "parameter " << j;
  }
  EXPECT_NEAR(reduced_chi_square_sum / realisations, 1.0, 0.1);
}

TEST(LeastSquares, UndeterminedParametersHaveInfiniteErrors) {
  // Two identical basis functions: only their sum is determined.
  const auto points = line_points_with_errors();
  const LeastSquaresResult fit = fit_linear(
      points, {[](double x) { return x; }, [](double x) { return x; }, [](double) { return 1.0; }});
  EXPECT_TRUE(std::isinf(fit.standard_errors[0]));
}

TEST(LeastSquares, NoDegreesOfFreedomLeft) {
  // Two points, two parameters: an exact fit. With errors the covariance is still known; without
  // errors the scatter cannot tell it, so the errors are NaN.
  std::vector<DataPoint> with_errors{{0.0, 1.0, 0.1}, {1.0, 3.0, 0.1}};
  std::vector<DataPoint> without_errors{{0.0, 1.0, std::nullopt}, {1.0, 3.0, std::nullopt}};
  const auto basis = std::vector<std::function<double(double)>>{[](double) { return 1.0; },
                                                                [](double x) { return x; }};
  const LeastSquaresResult known = fit_linear(with_errors, basis);
  EXPECT_NEAR(known.parameters[1], 2.0, 1e-14);
  EXPECT_NEAR(known.standard_errors[0], 0.1, 1e-14);  // var a = Sxx / D = 100 / 10000
  EXPECT_TRUE(std::isnan(known.reduced_chi_square));
  const LeastSquaresResult unknown = fit_linear(without_errors, basis);
  EXPECT_TRUE(std::isnan(unknown.standard_errors[0]));
}

TEST(LeastSquares, RejectsBadPoints) {
  const auto basis = std::vector<std::function<double(double)>>{[](double) { return 1.0; },
                                                                [](double x) { return x; }};
  EXPECT_EQ(
      field_of_error([&] {
        fit_linear(std::vector<DataPoint>{{0, 1, 0.1}, {1, 2, std::nullopt}, {2, 3, 0.1}}, basis);
      }),
      "points[1].y_error");
  EXPECT_EQ(field_of_error([&] {
              fit_linear(std::vector<DataPoint>{{0, 1, 0.1}, {1, 2, 0.0}, {2, 3, 0.1}}, basis);
            }),
            "points[1].y_error");
  EXPECT_EQ(field_of_error([&] {
              fit_linear(
                  std::vector<DataPoint>{
                      {0, 1, std::nullopt}, {1, 2, std::nullopt}, {NAN, 3, std::nullopt}},
                  basis);
            }),
            "points[2].x");
  EXPECT_EQ(field_of_error([&] {
              fit_linear(std::vector<DataPoint>{{0, 1, std::nullopt}}, basis);
            }),
            "points");
  EXPECT_EQ(field_of_error([&] {
              fit_least_squares(
                  std::vector<DataPoint>{
                      {0, 1, std::nullopt}, {1, 2, std::nullopt}, {2, 3, std::nullopt}},
                  decay_model(), Eigen::Vector2d(NAN, 1.0));
            }),
            "initial_parameters");
}

}  // namespace
}  // namespace meniscus::rheology
