#pragma once
// A scene field named by its path ("material.friction"), checked against the Scene descriptor,
// and set from a JSON value: how a campaign axis other than I, P* and liquid content works.
#include <google/protobuf/descriptor.h>
#include <google/protobuf/struct.pb.h>

#include <string>
#include <vector>

#include "meniscus/v1/scene.pb.h"

namespace meniscus::campaign::detail {

struct SceneField {
  std::string path;
  std::vector<const google::protobuf::FieldDescriptor*> chain;  // blocks, then the value's field
};

// Throws InputError(`field`, ...) naming the part of the path that is not a field of its block,
// or saying why the field cannot be an axis (a block, a list).
SceneField find_scene_field(const std::string& path, const std::string& field);

// Throws InputError(`field`, ...) when the value does not fit the field's type (a string for a
// number, 2.5 or -1 for a count).
void set_scene_field(v1::Scene& scene, const SceneField& target,
                     const google::protobuf::Value& value, const std::string& field);

// "0.3", "\"abc\"", "true", "null", "a list", "an object": for messages.
std::string value_text(const google::protobuf::Value& value);

}  // namespace meniscus::campaign::detail
