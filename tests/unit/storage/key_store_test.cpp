// The CURVE allow-list: allow, replace, revoke, and one public key per name.
#include <gtest/gtest.h>

#include "meniscus/storage/key_store.hpp"
#include "meniscus/storage/schema.hpp"
#include "temp_database.hpp"

namespace meniscus::storage {
namespace {

constexpr const char* kKeyA = "rq:rM>}U?@Lns47E1%kR.o@n%FcmmsL/@{H8]yf7";
constexpr const char* kKeyB = "Yne@$w-vo<fVvi]a<NY6T1ed:M$fCG*[IaLV{hID";

TEST(KeyStore, AllowedKeysAreFoundByNameAndByPublicKeyUntilRevoked) {
  testing::TempDatabase file;
  Database db = open_and_migrate(file.path());
  KeyStore keys(db);
  const v1::ClientKey allowed = keys.allow("alice", kKeyA, v1::ROLE_SUBMITTER, "local");
  EXPECT_EQ(allowed.role(), v1::ROLE_SUBMITTER);
  EXPECT_EQ(allowed.allowed_by(), "local");
  EXPECT_GT(allowed.allowed_unix_ms(), 0);
  EXPECT_EQ(keys.allowed_by_public_key(kKeyA)->name(), "alice");
  EXPECT_EQ(keys.allowed_by_name("alice")->public_key(), kKeyA);

  const auto revoked = keys.revoke("alice");
  ASSERT_TRUE(revoked);
  EXPECT_GT(revoked->revoked_unix_ms(), 0);
  EXPECT_FALSE(keys.allowed_by_public_key(kKeyA));
  EXPECT_FALSE(keys.allowed_by_name("alice"));
  EXPECT_TRUE(keys.list(false).empty());
  EXPECT_EQ(keys.list(true).size(), 1u);
  EXPECT_FALSE(keys.revoke("nobody"));
}

TEST(KeyStore, AllowingANameAgainGivesItTheNewKeyAndRole) {
  testing::TempDatabase file;
  Database db = open_and_migrate(file.path());
  KeyStore keys(db);
  keys.allow("rheometer", kKeyA, v1::ROLE_ACQUISITION, "local");
  keys.revoke("rheometer");
  const v1::ClientKey again = keys.allow("rheometer", kKeyB, v1::ROLE_READER, "admin");
  EXPECT_EQ(again.public_key(), kKeyB);
  EXPECT_EQ(again.role(), v1::ROLE_READER);
  EXPECT_EQ(again.revoked_unix_ms(), 0);
  EXPECT_FALSE(keys.allowed_by_public_key(kKeyA));
  EXPECT_EQ(keys.list(true).size(), 1u);
}

TEST(KeyStore, APublicKeyBelongsToOneName) {
  testing::TempDatabase file;
  Database db = open_and_migrate(file.path());
  KeyStore keys(db);
  keys.allow("alice", kKeyA, v1::ROLE_READER, "local");
  EXPECT_THROW(keys.allow("mallory", kKeyA, v1::ROLE_ADMIN, "local"), std::invalid_argument);
  EXPECT_FALSE(keys.allowed_by_name("mallory"));
}

}  // namespace
}  // namespace meniscus::storage
