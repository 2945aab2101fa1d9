#pragma once
// Typed access to the client keys of a CURVE daemon (table client_keys). Same conventions as
// JobStore: writes on the writer thread (or a CLI's own connection with --db), reads on a
// connection of their own.
#include <optional>
#include <string>
#include <vector>

#include "meniscus/storage/database.hpp"
#include "meniscus/v1/access.pb.h"

namespace meniscus::storage {

class KeyStore {
 public:
  explicit KeyStore(Database& db) : db_(db) {}

  // Adds the key, or gives the name a new key and role (and allows it again if it was revoked).
  // Throws std::invalid_argument when another name holds this public key.
  v1::ClientKey allow(const std::string& name, const std::string& public_key, v1::Role role,
                      const std::string& allowed_by);
  // nullopt: no such name. Revoking twice keeps the first time.
  std::optional<v1::ClientKey> revoke(const std::string& name);
  std::vector<v1::ClientKey> list(bool include_revoked);

  // The allowed (not revoked) key with this public key, or with this name.
  std::optional<v1::ClientKey> allowed_by_public_key(const std::string& public_key);
  std::optional<v1::ClientKey> allowed_by_name(const std::string& name);

 private:
  std::optional<v1::ClientKey> find(const std::string& column, const std::string& value,
                                    bool allowed_only);

  Database& db_;
};

}  // namespace meniscus::storage
