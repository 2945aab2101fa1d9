#pragma once
// How many time steps a planned run needs, and the limit on them that `meniscus run --max-steps`
// and meniscusd's max_steps both apply. Counts are doubles: a scene with an absurd time step
// needs more steps than any integer holds, and its refusal must still say how many.
#include <cstdint>
#include <optional>
#include <string>

#include "meniscus/scene/derive.hpp"

namespace meniscus::scene {

// The default limit on the steps of one sheared run (and of one preparation).
inline constexpr std::uint64_t kDefaultMaxSteps = 2'000'000'000;

// Steps of the sheared run: strain / (shear rate x time step).
double sheared_steps(const RunPlan& plan);
// Steps of the preparation at most, when it runs to its time cap.
double preparation_steps(const RunPlan& plan);

// "2000000" for counts an integer holds exactly, "8.6e+27" beyond.
std::string step_count_text(double steps);

// Why the plan is over the limit (sheared run first, then preparation), or nullopt when it is
// within it. The text names the scene fields that set the count.
std::optional<std::string> step_limit_excess(const RunPlan& plan, std::uint64_t max_steps);

}  // namespace meniscus::scene
