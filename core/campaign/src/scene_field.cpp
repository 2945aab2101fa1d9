#include "scene_field.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>

#include "meniscus/common/error.hpp"

namespace meniscus::campaign::detail {
namespace {

using google::protobuf::FieldDescriptor;
using google::protobuf::Value;

std::string number_text(double number) {
  std::ostringstream text;
  text << number;
  return text.str();
}

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  std::istringstream in(path);
  for (std::string part; std::getline(in, part, '.');) parts.push_back(part);
  return parts;
}

double number_of(const Value& value, const std::string& field) {
  if (value.kind_case() != Value::kNumberValue || !std::isfinite(value.number_value()))
    throw InputError(field, "must be a number (got " + value_text(value) + ")");
  return value.number_value();
}

// A whole number within [low, high], for the integer fields (grains.count, run.seed).
template <class Integer>
Integer integer_of(const Value& value, const std::string& field) {
  const double number = number_of(value, field);
  constexpr double low = static_cast<double>(std::numeric_limits<Integer>::lowest());
  constexpr double high = static_cast<double>(std::numeric_limits<Integer>::max());
  if (number != std::floor(number) || number < low || number > high)
    throw InputError(field, "must be a whole number in [" + number_text(low) + ", " +
                                number_text(high) + "] (got " + value_text(value) + ")");
  return static_cast<Integer>(number);
}

}  // namespace

std::string value_text(const Value& value) {
  switch (value.kind_case()) {
    case Value::kNumberValue:
      return number_text(value.number_value());
    case Value::kStringValue:
      return "\"" + value.string_value() + "\"";
    case Value::kBoolValue:
      return value.bool_value() ? "true" : "false";
    case Value::kListValue:
      return "a list";
    case Value::kStructValue:
      return "an object";
    default:
      return "null";
  }
}

SceneField find_scene_field(const std::string& path, const std::string& field) {
  SceneField found{path, {}};
  const google::protobuf::Descriptor* block = v1::Scene::descriptor();
  const std::vector<std::string> parts = split_path(path);
  if (parts.empty()) throw InputError(field, "an empty axis name");
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (block == nullptr)
      throw InputError(field, "\"" + parts[i - 1] + "\" is a value, not a block with fields");
    const FieldDescriptor* f = block->FindFieldByName(parts[i]);
    if (f == nullptr)
      throw InputError(field, "no such scene field: \"" + parts[i] + "\" is not a field of " +
                                  (i == 0 ? std::string("the scene") : parts[i - 1]));
    if (f->is_repeated()) throw InputError(field, "a list field cannot be an axis");
    found.chain.push_back(f);
    block = f->cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE ? f->message_type() : nullptr;
  }
  if (block != nullptr)
    throw InputError(field, "\"" + parts.back() + "\" is a block: name one of its fields");
  return found;
}

void set_scene_field(v1::Scene& scene, const SceneField& target, const Value& value,
                     const std::string& field) {
  google::protobuf::Message* message = &scene;
  for (std::size_t i = 0; i + 1 < target.chain.size(); ++i)
    message = message->GetReflection()->MutableMessage(message, target.chain[i]);
  const FieldDescriptor* leaf = target.chain.back();
  const google::protobuf::Reflection& r = *message->GetReflection();
  switch (leaf->cpp_type()) {
    case FieldDescriptor::CPPTYPE_DOUBLE:
      r.SetDouble(message, leaf, number_of(value, field));
      return;
    case FieldDescriptor::CPPTYPE_FLOAT:
      r.SetFloat(message, leaf, static_cast<float>(number_of(value, field)));
      return;
    case FieldDescriptor::CPPTYPE_UINT32:
      r.SetUInt32(message, leaf, integer_of<std::uint32_t>(value, field));
      return;
    case FieldDescriptor::CPPTYPE_INT32:
      r.SetInt32(message, leaf, integer_of<std::int32_t>(value, field));
      return;
    case FieldDescriptor::CPPTYPE_BOOL:
      if (value.kind_case() != Value::kBoolValue)
        throw InputError(field, "must be true or false (got " + value_text(value) + ")");
      r.SetBool(message, leaf, value.bool_value());
      return;
    case FieldDescriptor::CPPTYPE_STRING:
      if (value.kind_case() != Value::kStringValue)
        throw InputError(field, "must be a string (got " + value_text(value) + ")");
      r.SetString(message, leaf, value.string_value());
      return;
    default:
      throw InputError(field, "this field's type cannot be an axis");
  }
}

}  // namespace meniscus::campaign::detail
