#include "key_requests.hpp"

#include <spdlog/spdlog.h>

#include <stdexcept>

#include "meniscus/bus/curve_keys.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/proto/roles.hpp"
#include "meniscus/storage/key_store.hpp"
#include "refusal.hpp"

namespace meniscus::daemon {
namespace {

void check_name(const std::string& name) {
  try {
    bus::check_key_name(name);
  } catch (const InputError& e) {
    throw Refusal(v1::Error::INVALID_ARGUMENT, e.what(), "name");
  }
}

}  // namespace

KeyRequests::KeyRequests(const std::string& db_path, storage::Writer& writer)
    : writer_(writer), reader_(storage::Database::open(db_path)) {}

bool KeyRequests::handle(const v1::Request& request, const Caller& caller, v1::Reply& reply) {
  switch (request.body_case()) {
    case v1::Request::kAllowKey:
      *reply.mutable_allow_key()->mutable_key() = allow(request.allow_key(), caller);
      return true;
    case v1::Request::kRevokeKey:
      *reply.mutable_revoke_key()->mutable_key() = revoke(request.revoke_key(), caller);
      return true;
    case v1::Request::kListKeys: {
      v1::ListKeysReply& listed = *reply.mutable_list_keys();  // set even when empty
      for (auto& key : storage::KeyStore(reader_).list(request.list_keys().include_revoked()))
        *listed.add_keys() = std::move(key);
      return true;
    }
    default:
      return false;
  }
}

v1::ClientKey KeyRequests::allow(const v1::AllowKey& allow, const Caller& caller) {
  check_name(allow.name());
  if (!bus::is_z85_key(allow.public_key())) {
    throw Refusal(v1::Error::INVALID_ARGUMENT, "public_key is not a 40-character Z85 key",
                  "public_key");
  }
  if (allow.role() == v1::ROLE_UNSPECIFIED || !v1::Role_IsValid(allow.role())) {
    throw Refusal(v1::Error::INVALID_ARGUMENT, "role must be one of " + proto::role_names(),
                  "role");
  }
  try {
    const v1::ClientKey key = writer_.run([&](storage::Database& db) {
      return storage::KeyStore(db).allow(allow.name(), allow.public_key(), allow.role(),
                                         caller.name);
    });
    spdlog::info("key {} allowed as {} by {}", key.name(), proto::role_name(key.role()),
                 caller.name);
    return key;
  } catch (const std::invalid_argument& e) {
    throw Refusal(v1::Error::INVALID_ARGUMENT, e.what(), "public_key");
  }
}

v1::ClientKey KeyRequests::revoke(const v1::RevokeKey& revoke, const Caller& caller) {
  check_name(revoke.name());
  const auto key = writer_.run(
      [&](storage::Database& db) { return storage::KeyStore(db).revoke(revoke.name()); });
  if (!key) throw Refusal(v1::Error::NOT_FOUND, "no key named " + revoke.name(), "name");
  spdlog::info("key {} revoked by {}", key->name(), caller.name);
  return *key;
}

}  // namespace meniscus::daemon
