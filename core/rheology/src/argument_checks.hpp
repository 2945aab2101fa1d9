#pragma once
// Argument checks shared by the rheology sources: each throws meniscus::InputError naming the
// field.
#include <cmath>
#include <string>

#include "meniscus/common/error.hpp"

namespace meniscus::rheology::detail {

inline void require_finite(const char* field, double value) {
  if (!std::isfinite(value)) throw InputError(field, "must be a finite number");
}

inline void require_positive(const char* field, double value) {
  if (!std::isfinite(value) || value <= 0.0)
    throw InputError(field, "must be a positive finite number, got " + std::to_string(value));
}

inline void require_non_negative(const char* field, double value) {
  if (!std::isfinite(value) || value < 0.0)
    throw InputError(field, "must be a non-negative finite number, got " + std::to_string(value));
}

}  // namespace meniscus::rheology::detail
