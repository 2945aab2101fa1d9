#pragma once
// The roles of client keys (access.proto) by the names users type (`--role reader`) and the
// database stores: the enum's names without ROLE_, in lower case. And the one rule of what a
// role may do.
#include <optional>
#include <string>
#include <string_view>

#include "meniscus/v1/access.pb.h"

namespace meniscus::proto {

// "reader", "acquisition", "submitter", "admin"; "unspecified" for ROLE_UNSPECIFIED.
std::string role_name(v1::Role role);
// nullopt for anything else, "unspecified" included.
std::optional<v1::Role> parse_role(std::string_view name);
// The names in order, for help texts: "reader|acquisition|submitter|admin".
std::string role_names();

// Whether a key of role `have` may do what needs `need`: every role may read, admin may do
// everything, the others only their own kind.
bool role_allows(v1::Role have, v1::Role need);

}  // namespace meniscus::proto
