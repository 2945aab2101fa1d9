#include "meniscus/scene/scene_io.hpp"

#include <fstream>
#include <sstream>

#include "meniscus/common/error.hpp"
#include "meniscus/proto/json.hpp"

namespace meniscus::scene {

meniscus::v1::Scene parse_scene_json(std::string_view json, std::string_view source) {
  meniscus::v1::Scene scene;
  const auto status = proto::from_json(json, scene, proto::UnknownFields::kRejected);
  if (!status.ok()) {
    // protobuf names the field it could not map ("Cannot find field: xyz ..."): pass it on.
    throw InputError(std::string(source), "not a valid scene: " + std::string(status.message()));
  }
  return scene;
}

meniscus::v1::Scene load_scene_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open the scene file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_scene_json(text.str(), path);
}

std::string scene_to_json(const meniscus::v1::Scene& scene) {
  // Only the fields the scene sets: the file reads as the scene was written.
  return proto::to_json(scene, {.indented = true, .unset_fields_shown = false});
}

}  // namespace meniscus::scene
