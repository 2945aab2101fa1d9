// libFuzzer target of the accuracy-model reader (`meniscus quote --model`, PutAccuracyModel):
// protobuf JSON with unknown fields refused, then check_model. A model it accepts must print and
// read back unchanged, and price the example scenes (an accuracy target resolved on the grid, and
// a scene whose knobs are given) without undefined behaviour.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_support.hpp"
#include "meniscus/accuracy/choose.hpp"
#include "meniscus/accuracy/model.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/scene/scene_io.hpp"
#include "proto_equality.hpp"

namespace accuracy = meniscus::accuracy;

namespace {

const std::vector<meniscus::v1::Scene>& example_scenes() {
  static const std::vector<meniscus::v1::Scene> scenes = {
      meniscus::scene::load_scene_file(MENISCUS_EXAMPLES_DIR "/scenes/dry-accuracy.json"),
      meniscus::scene::load_scene_file(MENISCUS_EXAMPLES_DIR "/scenes/wet-quick.json")};
  return scenes;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  meniscus::v1::CostAndErrorModel model;
  try {
    model = accuracy::model_from_json(std::string(meniscus::fuzz::bytes_of(data, size)), "fuzz");
  } catch (const meniscus::InputError&) {
    return 0;
  }
  const auto reread = accuracy::model_from_json(accuracy::model_to_json(model), "reread");
  meniscus::fuzz::require(meniscus::fuzz::same_message(model, reread),
                          "a model changes when printed and read back");
  for (const auto& scene : example_scenes()) {
    try {
      (void)accuracy::quote_to_json(accuracy::quote_scene(scene, model));
    } catch (const meniscus::InputError&) {
      // no configuration meets the target under this model: a refusal, not a fault
    }
  }
  return 0;
}
