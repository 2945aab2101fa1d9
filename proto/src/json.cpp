#include "meniscus/proto/json.hpp"

namespace meniscus::proto {

std::string to_json(const google::protobuf::Message& message, JsonPrint print) {
  google::protobuf::util::JsonPrintOptions options;
  options.preserve_proto_field_names = true;
  options.add_whitespace = print.indented;
  options.always_print_primitive_fields = print.unset_fields_shown;
  std::string json;
  const auto status = google::protobuf::util::MessageToJsonString(message, &json, options);
  if (!status.ok()) throw JsonError(message.GetTypeName() + " to JSON: " + status.ToString());
  return json;
}

google::protobuf::util::Status from_json(std::string_view json, google::protobuf::Message& message,
                                         UnknownFields unknown) {
  google::protobuf::util::JsonParseOptions options;
  options.ignore_unknown_fields = unknown == UnknownFields::kIgnored;
  return google::protobuf::util::JsonStringToMessage(
      google::protobuf::StringPiece(json.data(), json.size()), &message, options);
}

}  // namespace meniscus::proto
