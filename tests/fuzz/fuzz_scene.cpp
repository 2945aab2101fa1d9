// libFuzzer target of the scene reader (`meniscus run`, SubmitJob's stored scenes): strict JSON,
// then protobuf's mapping, then the planner's validation. What it reads must print and read back
// unchanged (the daemon stores a scene as the JSON it prints and reads it again for GetJob).
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/scene/derive.hpp"
#include "meniscus/scene/scene_bytes.hpp"
#include "meniscus/scene/scene_io.hpp"
#include "meniscus/scene/step_limits.hpp"
#include "proto_equality.hpp"

namespace scene = meniscus::scene;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  meniscus::v1::Scene parsed;
  try {
    parsed = scene::parse_scene_json(meniscus::fuzz::bytes_of(data, size), "fuzz-scene");
  } catch (const meniscus::InputError&) {
    return 0;
  }
  const meniscus::v1::Scene reread =
      scene::parse_scene_json(scene::scene_to_json(parsed), "reread");
  meniscus::fuzz::require(meniscus::fuzz::same_message(parsed, reread),
                          "a scene changes when printed and read back");
  (void)scene::deterministic_bytes(parsed);
  try {
    const scene::RunPlan plan = scene::plan_run(parsed, 1);
    (void)scene::step_count_text(scene::sheared_steps(plan));
    (void)scene::step_count_text(scene::preparation_steps(plan));
    (void)scene::step_limit_excess(plan, scene::kDefaultMaxSteps);
  } catch (const meniscus::InputError&) {
  }
  return 0;
}
