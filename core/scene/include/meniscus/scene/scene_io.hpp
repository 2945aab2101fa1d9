#pragma once
// Reading a scene: protobuf's JSON mapping, unknown fields rejected with their name.
#include <string>
#include <string_view>

#include "meniscus/v1/scene.pb.h"

namespace meniscus::scene {

// Parses protobuf JSON; throws meniscus::InputError naming `source` and the offending field.
meniscus::v1::Scene parse_scene_json(std::string_view json, std::string_view source = "scene");
meniscus::v1::Scene load_scene_file(const std::string& path);
std::string scene_to_json(const meniscus::v1::Scene& scene);

}  // namespace meniscus::scene
