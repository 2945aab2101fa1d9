#pragma once
// Protobuf's JSON mapping as Meniscus uses it everywhere: the field names of the .proto files
// (snake_case, as the specs publish them), and parsing that either refuses or skips a field it
// does not know.
#include <google/protobuf/message.h>
#include <google/protobuf/util/json_util.h>

#include <stdexcept>
#include <string>
#include <string_view>

namespace meniscus::proto {

// The two ways the public outputs differ (summary.json, scene.json, the CLI's --json and the
// stored JSON are each kept as they have always been printed).
struct JsonPrint {
  bool indented = false;           // line breaks and indentation, for files people read
  bool unset_fields_shown = true;  // fields at their default (0, "", false) printed too
};

// A message that cannot be printed (it holds no text protobuf can map, e.g. invalid UTF-8).
class JsonError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws JsonError when protobuf cannot print the message.
std::string to_json(const google::protobuf::Message& message, JsonPrint print = {});

enum class UnknownFields {
  kRejected,  // input written by people: a misspelt field is an error that names it
  kIgnored,   // written by another build: keep the fields this one knows
};

// Protobuf's status; on failure its message names the field or value it could not map.
google::protobuf::util::Status from_json(std::string_view json, google::protobuf::Message& message,
                                         UnknownFields unknown);

}  // namespace meniscus::proto
