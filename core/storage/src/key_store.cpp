#include "meniscus/storage/key_store.hpp"

#include <stdexcept>

#include "meniscus/proto/roles.hpp"
#include "meniscus/storage/job_store.hpp"

namespace meniscus::storage {
namespace {

constexpr const char* kColumns =
    "name, public_key, role, allowed_by, allowed_unix_ms, revoked_unix_ms FROM client_keys";

v1::ClientKey key_from_row(const Statement& row) {
  v1::ClientKey key;
  key.set_name(row.column_text(0));
  key.set_public_key(row.column_text(1));
  key.set_role(proto::parse_role(row.column_text(2)).value_or(v1::ROLE_UNSPECIFIED));
  key.set_allowed_by(row.column_text(3));
  key.set_allowed_unix_ms(row.column_int(4));
  key.set_revoked_unix_ms(row.column_is_null(5) ? 0 : row.column_int(5));
  return key;
}

}  // namespace

v1::ClientKey KeyStore::allow(const std::string& name, const std::string& public_key, v1::Role role,
                              const std::string& allowed_by) {
  Transaction transaction(db_);
  Statement holder = db_.prepare("SELECT name FROM client_keys WHERE public_key = ?");
  holder.bind(1, public_key);
  if (holder.step() && holder.column_text(0) != name) {
    throw std::invalid_argument("this public key is already allowed as " + holder.column_text(0));
  }
  db_.prepare(
         "INSERT INTO client_keys (name, public_key, role, allowed_by, allowed_unix_ms) "
         "VALUES (?1, ?2, ?3, ?4, ?5) ON CONFLICT (name) DO UPDATE SET public_key = ?2, "
         "role = ?3, allowed_by = ?4, allowed_unix_ms = ?5, revoked_unix_ms = NULL")
      .bind_all(name, public_key, proto::role_name(role), allowed_by, now_unix_ms())
      .run();
  transaction.commit();
  return *find("name", name, false);
}

std::optional<v1::ClientKey> KeyStore::revoke(const std::string& name) {
  db_.prepare(
         "UPDATE client_keys SET revoked_unix_ms = ?2 WHERE name = ?1 AND revoked_unix_ms IS NULL")
      .bind_all(name, now_unix_ms())
      .run();
  return find("name", name, false);
}

std::vector<v1::ClientKey> KeyStore::list(bool include_revoked) {
  Statement rows =
      db_.prepare(std::string("SELECT ") + kColumns +
                  (include_revoked ? "" : " WHERE revoked_unix_ms IS NULL") + " ORDER BY name");
  std::vector<v1::ClientKey> keys;
  while (rows.step()) keys.push_back(key_from_row(rows));
  return keys;
}

std::optional<v1::ClientKey> KeyStore::allowed_by_public_key(const std::string& public_key) {
  return find("public_key", public_key, true);
}

std::optional<v1::ClientKey> KeyStore::allowed_by_name(const std::string& name) {
  return find("name", name, true);
}

std::optional<v1::ClientKey> KeyStore::find(const std::string& column, const std::string& value,
                                            bool allowed_only) {
  // `column` is one of our two literals, never input.
  Statement row = db_.prepare(std::string("SELECT ") + kColumns + " WHERE " + column + " = ?" +
                              (allowed_only ? " AND revoked_unix_ms IS NULL" : ""));
  row.bind(1, value);
  if (!row.step()) return std::nullopt;
  return key_from_row(row);
}

}  // namespace meniscus::storage
