#pragma once
// Small weighted least squares: Levenberg-Marquardt for nonlinear models of one variable, and a
// direct solve for models linear in their parameters. Used by the constitutive fits (fits.hpp).
#include <cstddef>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include <Eigen/Dense>

namespace meniscus::rheology {

// One measured point; y_error is the standard uncertainty of y when known.
struct DataPoint {
  double x = 0;
  double y = 0;
  std::optional<double> y_error;
};

// y = value(x, p); gradient(x, p) = dy/dp. Without a gradient, central differences are used.
struct Model {
  std::function<double(double, const Eigen::VectorXd&)> value;
  std::function<Eigen::VectorXd(double, const Eigen::VectorXd&)> gradient;
};

struct LeastSquaresOptions {
  int max_iterations = 500;
  double step_tolerance = 1e-13;  // converged when every |step_j| <= tol * (|p_j| + tol)
  double initial_damping = 1e-3;  // Marquardt's lambda, relative to diag(J^T W J)
};

struct LeastSquaresResult {
  Eigen::VectorXd parameters;
  Eigen::VectorXd standard_errors;  // sqrt(diag(covariance))
  Eigen::MatrixXd covariance;
  // With y errors: sum ((y - f) / y_error)^2 and covariance (J^T W J)^-1, W = 1 / y_error^2.
  // Without: the plain sum of squared residuals, unit weights, and the covariance scaled by the
  // reduced chi^2 (the scatter estimates the errors). With no degrees of freedom left, that scale
  // is unknown: reduced_chi_square and the errors are then NaN.
  double chi_square = 0;
  std::size_t degrees_of_freedom = 0;
  double reduced_chi_square = 0;
  bool errors_given = false;
  bool converged = false;
  int iterations = 0;
};

// Throws InputError for non-finite points ("points[i].x"), errors that are not positive or given
// for some points only ("points[i].y_error"), fewer points than parameters ("points"), or a model
// that is not finite at the initial parameters ("initial_parameters"). Parameters the data do not
// determine (singular J^T W J) get infinite standard errors.
LeastSquaresResult fit_least_squares(std::span<const DataPoint> points, const Model& model,
                                     const Eigen::VectorXd& initial_parameters,
                                     const LeastSquaresOptions& options = {});

// y = sum_j p_j basis_j(x), solved directly (QR); same conventions as fit_least_squares.
LeastSquaresResult fit_linear(std::span<const DataPoint> points,
                              const std::vector<std::function<double(double)>>& basis);

}  // namespace meniscus::rheology
