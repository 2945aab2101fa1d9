#pragma once
// Who may do what (the security model of docs/security.md, in one place): the caller of a request
// from its connection, the role each request needs, and the owner rule for jobs, runs and
// campaigns.
#include <string>
#include <string_view>

#include "meniscus/storage/database.hpp"
#include "meniscus/v1/bus.pb.h"

namespace meniscus::daemon {

// Where a request came from: the network address, and with CURVE the name of the key that the
// ZAP handler let in (its ZMTP User-Id). An empty key name: no CURVE on this socket.
struct Peer {
  std::string address;
  std::string key_name;
};

// Who a request acts as. Without CURVE (a loopback daemon with no keys) every caller is an admin
// named by the request's `client` (or its address), as a single-user lab PC expects.
struct Caller {
  std::string name;
  v1::Role role = v1::ROLE_UNSPECIFIED;
  bool authenticated = false;
};

// Resolves the caller: with a key, its name and current role from `keys` (a revoked key is
// refused with PERMISSION_DENIED, even on a connection opened before the revocation).
// Throws Refusal.
Caller resolve_caller(const v1::Request& request, const Peer& peer, storage::Database& keys);

// The role a request's body needs.
v1::Role required_role(v1::Request::BodyCase body);
// Refuses (PERMISSION_DENIED, field "role") a request the caller's role does not allow.
void require_role(const Caller& caller, v1::Request::BodyCase body);
// Refuses (PERMISSION_DENIED, field "owner") acting on `what` (e.g. "job 7") owned by `owner`
// unless the caller is its owner or an admin.
void require_owner(const Caller& caller, std::string_view owner, const std::string& what);

}  // namespace meniscus::daemon
