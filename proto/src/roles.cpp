#include "meniscus/proto/roles.hpp"

#include <cctype>

namespace meniscus::proto {
namespace {

constexpr std::string_view kEnumPrefix = "ROLE_";

}  // namespace

std::string role_name(v1::Role role) {
  std::string name = v1::Role_Name(role).substr(kEnumPrefix.size());
  for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return name;
}

std::optional<v1::Role> parse_role(std::string_view name) {
  std::string enum_name(kEnumPrefix);
  for (const char c : name) {
    if (!std::islower(static_cast<unsigned char>(c))) return std::nullopt;  // "READER" is not one
    enum_name += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  v1::Role role = v1::ROLE_UNSPECIFIED;
  if (!v1::Role_Parse(enum_name, &role) || role == v1::ROLE_UNSPECIFIED) return std::nullopt;
  return role;
}

std::string role_names() {
  std::string names;
  for (int value = v1::Role_MIN; value <= v1::Role_MAX; ++value) {
    if (!v1::Role_IsValid(value) || value == v1::ROLE_UNSPECIFIED) continue;
    if (!names.empty()) names += '|';
    names += role_name(static_cast<v1::Role>(value));
  }
  return names;
}

bool role_allows(v1::Role have, v1::Role need) {
  if (have == v1::ROLE_UNSPECIFIED) return false;
  return have == v1::ROLE_ADMIN || need == v1::ROLE_READER || have == need;
}

}  // namespace meniscus::proto
