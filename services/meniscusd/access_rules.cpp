#include "access_rules.hpp"

#include "meniscus/common/printable.hpp"
#include "meniscus/proto/roles.hpp"
#include "meniscus/storage/key_store.hpp"
#include "refusal.hpp"

namespace meniscus::daemon {

Caller resolve_caller(const v1::Request& request, const Peer& peer, storage::Database& keys) {
  if (peer.key_name.empty()) {
    std::string name = request.client().empty() ? peer.address : request.client();
    check_text(name, kMaxNameLength, "client");
    return {std::move(name), v1::ROLE_ADMIN, false};
  }
  const auto key = storage::KeyStore(keys).allowed_by_name(peer.key_name);
  if (!key) {
    throw Refusal(v1::Error::PERMISSION_DENIED,
                  "the key " + printable(peer.key_name) + " is no longer allowed", "role");
  }
  return {key->name(), key->role(), true};
}

v1::Role required_role(v1::Request::BodyCase body) {
  using R = v1::Request;
  switch (body) {
    case R::kSubmitJob:
    case R::kCancelJob:
    case R::kSetJobPriority:
    case R::kSubmitCampaign:
    case R::kCancelCampaign:
      return v1::ROLE_SUBMITTER;
    case R::kOpenRun:
    case R::kAppendSamples:
    case R::kFinishRun:
    case R::kPutTomography:
      return v1::ROLE_ACQUISITION;
    // An accuracy model prices and configures everybody's accuracy targets.
    case R::kPutAccuracyModel:
    case R::kAllowKey:
    case R::kRevokeKey:
    case R::kListKeys:
      return v1::ROLE_ADMIN;
    default:
      return v1::ROLE_READER;
  }
}

void require_role(const Caller& caller, v1::Request::BodyCase body) {
  const v1::Role needed = required_role(body);
  if (proto::role_allows(caller.role, needed)) return;
  throw Refusal(v1::Error::PERMISSION_DENIED,
                "the key " + caller.name + " has role " + proto::role_name(caller.role) +
                    "; this request needs " + proto::role_name(needed),
                "role");
}

void require_owner(const Caller& caller, std::string_view owner, const std::string& what) {
  if (caller.role == v1::ROLE_ADMIN || caller.name == owner) return;
  throw Refusal(v1::Error::PERMISSION_DENIED,
                what + " belongs to " + printable(owner) + ", not to " + caller.name +
                    " (only its owner or an admin may change it)",
                "owner");
}

}  // namespace meniscus::daemon
