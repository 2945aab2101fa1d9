#include "json_message.hpp"

#include <google/protobuf/util/json_util.h>

#include "meniscus/common/error.hpp"

namespace meniscus::campaign::detail {

void parse_json_message(std::string_view json, google::protobuf::Message& message,
                        const std::string& source, std::string_view what) {
  google::protobuf::util::JsonParseOptions options;
  options.ignore_unknown_fields = false;
  const auto status = google::protobuf::util::JsonStringToMessage(
      google::protobuf::StringPiece(json.data(), json.size()), &message, options);
  if (!status.ok())
    throw InputError(source,
                     "not a valid " + std::string(what) + ": " + std::string(status.message()));
}

}  // namespace meniscus::campaign::detail
