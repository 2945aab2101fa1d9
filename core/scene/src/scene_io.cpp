#include "meniscus/scene/scene_io.hpp"

#include <google/protobuf/util/json_util.h>

#include <fstream>
#include <sstream>

#include "meniscus/common/error.hpp"

namespace meniscus::scene {

meniscus::v1::Scene parse_scene_json(std::string_view json, std::string_view source) {
  meniscus::v1::Scene scene;
  google::protobuf::util::JsonParseOptions options;
  options.ignore_unknown_fields = false;
  const auto status = google::protobuf::util::JsonStringToMessage(
      google::protobuf::StringPiece(json.data(), json.size()), &scene, options);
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
  std::string json;
  google::protobuf::util::JsonPrintOptions options;
  options.add_whitespace = true;
  options.preserve_proto_field_names = true;
  (void)google::protobuf::util::MessageToJsonString(scene, &json, options);
  return json;
}

}  // namespace meniscus::scene
