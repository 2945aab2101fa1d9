#include "json_message.hpp"

#include "meniscus/common/error.hpp"
#include "meniscus/proto/json.hpp"

namespace meniscus::campaign::detail {

void parse_json_message(std::string_view json, google::protobuf::Message& message,
                        const std::string& source, std::string_view what) {
  const auto status = proto::from_json(json, message, proto::UnknownFields::kRejected);
  if (!status.ok())
    throw InputError(source,
                     "not a valid " + std::string(what) + ": " + std::string(status.message()));
}

}  // namespace meniscus::campaign::detail
