#pragma once
// Helpers shared by the constitutive fits.
#include <cmath>
#include <span>
#include <string>
#include <utility>

#include "meniscus/common/error.hpp"
#include "meniscus/rheology/fits.hpp"

namespace meniscus::rheology::detail {

inline void require_positive_x(std::span<const DataPoint> points, const char* what) {
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!(points[i].x > 0.0) || !std::isfinite(points[i].x))
      throw InputError("points[" + std::to_string(i) + "].x",
                       std::string("must be a positive ") + what);
}

inline Estimate estimate_of(const LeastSquaresResult& result, Eigen::Index parameter) {
  return {result.parameters[parameter], result.standard_errors[parameter]};
}

// The x of every point > 0 (the law's variable), and enough points for the law's parameters.
inline void require_fit_points(std::span<const DataPoint> points, const char* what,
                               std::size_t parameters, const char* parameter_names) {
  require_positive_x(points, what);
  if (points.size() < parameters)
    throw InputError(
        "points", "need at least " + std::to_string(parameters) + " points for " + parameter_names);
}

// A fit from its least-squares result: `fields` name the fit's estimates in the order of the
// result's parameters.
template <typename Fit, typename... Fields>
Fit fit_of(LeastSquaresResult details, Fields... fields) {
  Fit fit;
  Eigen::Index parameter = 0;
  ((fit.*fields = estimate_of(details, parameter++)), ...);
  fit.details = std::move(details);
  return fit;
}

}  // namespace meniscus::rheology::detail
