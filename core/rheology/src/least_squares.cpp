#include "meniscus/rheology/least_squares.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "meniscus/common/error.hpp"

namespace meniscus::rheology {
namespace {

// Checks the points and returns sqrt(weight) per point (1 when no errors are given).
Eigen::VectorXd validated_root_weights(std::span<const DataPoint> points, std::size_t parameters,
                                       bool& errors_given) {
  if (points.size() < parameters)
    throw InputError("points", "need at least " + std::to_string(parameters) +
                                   " points for as many parameters, got " +
                                   std::to_string(points.size()));
  errors_given = !points.empty() && points[0].y_error.has_value();
  Eigen::VectorXd root_weights(static_cast<Eigen::Index>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::string where = "points[" + std::to_string(i) + "]";
    if (!std::isfinite(points[i].x)) throw InputError(where + ".x", "must be finite");
    if (!std::isfinite(points[i].y)) throw InputError(where + ".y", "must be finite");
    if (points[i].y_error.has_value() != errors_given)
      throw InputError(where + ".y_error", "give y errors for every point or for none");
    if (errors_given) {
      const double error = *points[i].y_error;
      if (!std::isfinite(error) || error <= 0.0)
        throw InputError(where + ".y_error", "must be a positive finite uncertainty");
      root_weights[static_cast<Eigen::Index>(i)] = 1.0 / error;
    } else {
      root_weights[static_cast<Eigen::Index>(i)] = 1.0;
    }
  }
  return root_weights;
}

// Covariance, errors and chi^2 bookkeeping from the weighted Jacobian at the solution.
void finish(LeastSquaresResult& result, const Eigen::MatrixXd& weighted_jacobian, double chi_square,
            std::size_t point_count) {
  const auto parameters = weighted_jacobian.cols();
  result.chi_square = chi_square;
  result.degrees_of_freedom = point_count - static_cast<std::size_t>(parameters);
  result.reduced_chi_square = result.degrees_of_freedom > 0
                                  ? chi_square / static_cast<double>(result.degrees_of_freedom)
                                  : std::numeric_limits<double>::quiet_NaN();

  // (J^T W J)^-1 = R^-1 R^-T from a pivoted QR of the weighted Jacobian: better conditioned than
  // inverting the normal matrix.
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(weighted_jacobian);
  if (qr.rank() < parameters) {
    constexpr double undetermined = std::numeric_limits<double>::infinity();
    result.covariance = Eigen::MatrixXd::Constant(parameters, parameters, undetermined);
  } else {
    const Eigen::MatrixXd r =
        qr.matrixR().topLeftCorner(parameters, parameters).triangularView<Eigen::Upper>();
    const Eigen::MatrixXd r_inverse =
        r.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(parameters, parameters));
    const Eigen::MatrixXd permuted = r_inverse * r_inverse.transpose();
    const auto& permutation = qr.colsPermutation();
    result.covariance = permutation * permuted * permutation.transpose();
  }
  if (!result.errors_given) result.covariance *= result.reduced_chi_square;
  result.standard_errors = result.covariance.diagonal().cwiseSqrt();
}

}  // namespace

LeastSquaresResult fit_least_squares(std::span<const DataPoint> points, const Model& model,
                                     const Eigen::VectorXd& initial_parameters,
                                     const LeastSquaresOptions& options) {
  if (!model.value) throw InputError("model", "has no value function");
  const auto parameter_count = initial_parameters.size();
  if (parameter_count == 0) throw InputError("initial_parameters", "needs at least one parameter");
  LeastSquaresResult result;
  const Eigen::VectorXd root_weights = validated_root_weights(
      points, static_cast<std::size_t>(parameter_count), result.errors_given);
  const auto point_count = static_cast<Eigen::Index>(points.size());

  auto weighted_residuals = [&](const Eigen::VectorXd& p) {
    Eigen::VectorXd r(point_count);
    for (Eigen::Index i = 0; i < point_count; ++i) {
      const auto& point = points[static_cast<std::size_t>(i)];
      r[i] = root_weights[i] * (point.y - model.value(point.x, p));
    }
    return r;
  };
  auto gradient_at = [&](double x, const Eigen::VectorXd& p) -> Eigen::VectorXd {
    if (model.gradient) return model.gradient(x, p);
    Eigen::VectorXd g(parameter_count);
    for (Eigen::Index j = 0; j < parameter_count; ++j) {
      // Step ~ cbrt(epsilon) relative: balances truncation and rounding of central differences.
      const double step = 6e-6 * std::max(std::abs(p[j]), 1e-8);
      Eigen::VectorXd up = p;
      Eigen::VectorXd down = p;
      up[j] += step;
      down[j] -= step;
      g[j] = (model.value(x, up) - model.value(x, down)) / (2.0 * step);
    }
    return g;
  };
  auto weighted_jacobian = [&](const Eigen::VectorXd& p) {
    Eigen::MatrixXd jacobian(point_count, parameter_count);
    for (Eigen::Index i = 0; i < point_count; ++i)
      jacobian.row(i) = root_weights[i] * gradient_at(points[static_cast<std::size_t>(i)].x, p);
    return jacobian;
  };

  Eigen::VectorXd p = initial_parameters;
  double chi_square = weighted_residuals(p).squaredNorm();
  if (!std::isfinite(chi_square))
    throw InputError("initial_parameters", "the model is not finite at the initial parameters");

  double damping = options.initial_damping;
  Eigen::MatrixXd jacobian = weighted_jacobian(p);
  for (result.iterations = 0; result.iterations < options.max_iterations; ++result.iterations) {
    const Eigen::VectorXd residuals = weighted_residuals(p);
    const Eigen::MatrixXd normal = jacobian.transpose() * jacobian;
    const Eigen::VectorXd downhill = jacobian.transpose() * residuals;
    // Marquardt scaling: damping relative to each parameter's curvature keeps steps unit-free.
    const Eigen::VectorXd scale = normal.diagonal().cwiseMax(1e-300);

    bool accepted = false;
    Eigen::VectorXd step;
    while (!accepted && damping < 1e16) {
      Eigen::MatrixXd damped = normal;
      damped.diagonal() += damping * scale;
      step = damped.ldlt().solve(downhill);
      const Eigen::VectorXd trial = p + step;
      const double trial_chi_square = weighted_residuals(trial).squaredNorm();
      if (std::isfinite(trial_chi_square) && trial_chi_square <= chi_square) {
        p = trial;
        chi_square = trial_chi_square;
        damping = std::max(damping / 10.0, 1e-12);
        accepted = true;
      } else {
        damping *= 10.0;
      }
    }
    // No downhill step even with heavy damping: p is a minimum to machine precision.
    if (!accepted) {
      result.converged = true;
      break;
    }
    jacobian = weighted_jacobian(p);
    const bool small_step = ((step.array().abs()) <=
                             options.step_tolerance * (p.array().abs() + options.step_tolerance))
                                .all();
    if (small_step || chi_square == 0.0) {
      result.converged = true;
      ++result.iterations;
      break;
    }
  }
  result.parameters = p;
  finish(result, jacobian, chi_square, points.size());
  return result;
}

LeastSquaresResult fit_linear(std::span<const DataPoint> points,
                              const std::vector<std::function<double(double)>>& basis) {
  const auto parameter_count = static_cast<Eigen::Index>(basis.size());
  if (parameter_count == 0) throw InputError("basis", "needs at least one function");
  LeastSquaresResult result;
  const Eigen::VectorXd root_weights = validated_root_weights(
      points, static_cast<std::size_t>(parameter_count), result.errors_given);
  const auto point_count = static_cast<Eigen::Index>(points.size());

  Eigen::MatrixXd design(point_count, parameter_count);
  Eigen::VectorXd observed(point_count);
  for (Eigen::Index i = 0; i < point_count; ++i) {
    const auto& point = points[static_cast<std::size_t>(i)];
    for (Eigen::Index j = 0; j < parameter_count; ++j)
      design(i, j) = root_weights[i] * basis[static_cast<std::size_t>(j)](point.x);
    observed[i] = root_weights[i] * point.y;
  }
  if (!design.allFinite()) throw InputError("basis", "is not finite at some point");
  result.parameters = design.colPivHouseholderQr().solve(observed);
  result.converged = true;
  finish(result, design, (observed - design * result.parameters).squaredNorm(), points.size());
  return result;
}

}  // namespace meniscus::rheology
