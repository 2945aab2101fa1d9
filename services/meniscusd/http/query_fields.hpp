#pragma once
// Query parameters into the fields of a request body, by the names of the .proto (so that the
// dashboard's filters are the bus's: `/api/jobs?states=running,queued&tag=demo`). Each bad
// parameter is refused (INVALID_ARGUMENT) with the parameter named in `field`.
#include <google/protobuf/message.h>

#include <cstdint>
#include <map>
#include <string>
#include <string_view>

namespace meniscus::daemon {

// httplib::Params' type: a parameter may come more than once.
using QueryParams = std::multimap<std::string, std::string>;

// Sets the scalar field `name` of `message` from `text`: numbers in full (no trailing text),
// booleans true/false/1/0, enum values by name ("JOB_STATE_RUNNING" or "running"); a repeated
// field takes a comma-separated list. Throws Refusal for an unknown field or a bad value.
void set_field_from_text(google::protobuf::Message& message, const std::string& name,
                         std::string_view text);

// Each parameter of `params` not in `skipped` into the field of its name. A non-repeated field
// given twice is refused.
void set_fields_from_query(google::protobuf::Message& message, const QueryParams& params,
                           std::initializer_list<std::string_view> skipped = {});

// The value of parameter `name` as a number, refused (naming it) unless it is one in full.
std::uint64_t parse_unsigned(const std::string& name, std::string_view text);
double parse_finite(const std::string& name, std::string_view text);

}  // namespace meniscus::daemon
