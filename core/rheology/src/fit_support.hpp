#pragma once
// Helpers shared by the constitutive fits.
#include <cmath>
#include <span>
#include <string>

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

}  // namespace meniscus::rheology::detail
