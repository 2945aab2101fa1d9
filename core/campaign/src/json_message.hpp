#pragma once
// The one place this library reads protobuf JSON, so that a shared helper can replace it.
#include <google/protobuf/message.h>

#include <string>
#include <string_view>

namespace meniscus::campaign::detail {

// Protobuf's JSON mapping with unknown fields refused; throws InputError(source, "not a valid
// <what>: ...") with protobuf's message, which names the field it could not map.
void parse_json_message(std::string_view json, google::protobuf::Message& message,
                        const std::string& source, std::string_view what);

}  // namespace meniscus::campaign::detail
