#include "meniscus/scene/scene_io.hpp"

#include <filesystem>
#include <string>

#include "meniscus/common/atomic_file.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/common/printable.hpp"
#include "meniscus/proto/json.hpp"
#include "strict_json.hpp"

namespace meniscus::scene {

namespace {

// A byte order mark, which Windows editors put before UTF-8 text: neither JSON nor content.
constexpr std::string_view kUtf8ByteOrderMark = "\xEF\xBB\xBF";

}  // namespace

meniscus::v1::Scene parse_scene_json(std::string_view json, std::string_view source) {
  if (json.starts_with(kUtf8ByteOrderMark)) json.remove_prefix(kUtf8ByteOrderMark.size());
  check_strict_json(json, source);
  meniscus::v1::Scene scene;
  const auto status = proto::from_json(json, scene, proto::UnknownFields::kRejected);
  if (!status.ok()) {
    // protobuf names the field it could not map ("Cannot find field: xyz ..."): pass it on.
    throw InputError(printable(source),
                     "not a valid scene: " + printable(std::string(status.message())));
  }
  return scene;
}

meniscus::v1::Scene load_scene_file(const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error))
    throw InputError(printable(path), "is a directory, not a scene file");
  const std::optional<std::string> text = read_whole_file(path);
  if (!text) throw InputError(printable(path), "cannot open the scene file");
  return parse_scene_json(*text, path);
}

std::string scene_to_json(const meniscus::v1::Scene& scene) {
  // Only the fields the scene sets: the file reads as the scene was written.
  return proto::to_json(scene, {.indented = true, .unset_fields_shown = false});
}

}  // namespace meniscus::scene
