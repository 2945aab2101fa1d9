#pragma once
// The admin's requests on the CURVE allow-list: AllowKey, RevokeKey, ListKeys. The ZAP handler
// reads the same table for every new connection, so a change applies without a restart.
#include <string>

#include "access_rules.hpp"
#include "meniscus/storage/database.hpp"
#include "meniscus/storage/writer.hpp"
#include "meniscus/v1/bus.pb.h"

namespace meniscus::daemon {

class KeyRequests {
 public:
  KeyRequests(const std::string& db_path, storage::Writer& writer);

  // False when the request is not a key request. Throws Refusal for a bad one.
  bool handle(const v1::Request& request, const Caller& caller, v1::Reply& reply);

 private:
  v1::ClientKey allow(const v1::AllowKey& allow, const Caller& caller);
  v1::ClientKey revoke(const v1::RevokeKey& revoke, const Caller& caller);

  storage::Writer& writer_;
  storage::Database reader_;
};

}  // namespace meniscus::daemon
