#include "meniscus/scene/step_limits.hpp"

#include <fmt/format.h>
#include <cmath>

namespace meniscus::scene {

double sheared_steps(const RunPlan& plan) {
  return plan.strain / (plan.shear_rate_per_s * plan.timestep_s);
}

double preparation_steps(const RunPlan& plan) {
  return std::ceil(plan.preparation_max_time_s / plan.timestep_s);
}

std::string step_count_text(double steps) {
  // Below 2^53 every integer is a double: print it whole; above, the digits would be invented.
  if (std::isfinite(steps) && std::abs(steps) < 0x1p53) return fmt::format("{:.0f}", steps);
  return fmt::format("{:.2g}", steps);
}

std::optional<std::string> step_limit_excess(const RunPlan& plan, std::uint64_t max_steps) {
  const double limit = static_cast<double>(max_steps);
  const double sheared = sheared_steps(plan);
  const double preparation = preparation_steps(plan);
  // Written as !(<=) so that a NaN count is over the limit too.
  std::string need;
  if (!(sheared <= limit)) {
    need =
        fmt::format("the sheared run needs about {} steps (run.strain {:g} at {:.3g} s per step)",
                    step_count_text(sheared), plan.strain, plan.timestep_s);
  } else if (!(preparation <= limit)) {
    need = fmt::format(
        "the preparation may need up to {} steps (its time cap of {:.3g} s, "
        "preparation.max_time_over_inertial, at {:.3g} s per step)",
        step_count_text(preparation), plan.preparation_max_time_s, plan.timestep_s);
  } else {
    return std::nullopt;
  }
  return need + ", over the limit max_steps = " + std::to_string(max_steps);
}

}  // namespace meniscus::scene
