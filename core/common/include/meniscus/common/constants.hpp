#pragma once
#include <numbers>

namespace meniscus {
inline constexpr double kPi = std::numbers::pi;
}  // namespace meniscus
