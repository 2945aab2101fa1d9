// CURVE key files: what `meniscus keys new` writes reads back, the secret file is private, a key
// is never replaced, and a bad file names its line.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <vector>

#include "meniscus/bus/curve_keys.hpp"
#include "meniscus/common/error.hpp"

namespace meniscus::bus {
namespace {

class KeyFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device random;
    folder_ = std::filesystem::temp_directory_path() /
              ("meniscus-keys-test-" + std::to_string(random()) + std::to_string(random()));
    std::filesystem::create_directories(folder_);
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }
  std::filesystem::path folder_;
};

TEST_F(KeyFolder, AWrittenPairReadsBackWithAPrivateSecretFile) {
  ASSERT_TRUE(curve_available());
  const CurveKeyPair pair = new_key_pair("rheometer-1");
  EXPECT_TRUE(is_z85_key(pair.public_key));
  EXPECT_TRUE(is_z85_key(pair.secret_key));
  write_key_files(pair, folder_);

  const CurveKeyPair secret = read_key_file(folder_ / "rheometer-1.key");
  EXPECT_EQ(secret.name, "rheometer-1");
  EXPECT_EQ(secret.public_key, pair.public_key);
  EXPECT_EQ(secret.secret_key, pair.secret_key);
  const CurveKeyPair public_only = read_key_file(folder_ / "rheometer-1.pub");
  EXPECT_EQ(public_only.public_key, pair.public_key);
  EXPECT_TRUE(public_only.secret_key.empty());

  struct stat info {};
  ASSERT_EQ(stat((folder_ / "rheometer-1.key").c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 0777, 0600u);
  EXPECT_FALSE(std::filesystem::exists(folder_ / "rheometer-1.key.tmp"));
}

TEST_F(KeyFolder, AnExistingSecretKeyIsNeverReplaced) {
  write_key_files(new_key_pair("admin"), folder_);
  const std::string before = read_key_file(folder_ / "admin.key").secret_key;
  EXPECT_THROW(write_key_files(new_key_pair("admin"), folder_), InputError);
  EXPECT_EQ(read_key_file(folder_ / "admin.key").secret_key, before);
}

TEST_F(KeyFolder, ABadKeyFileNamesItsLine) {
  const auto path = folder_ / "broken.key";
  std::ofstream(path) << "metadata\n    name = \"broken\"\ncurve\n    public-key = \"short\"\n";
  try {
    read_key_file(path);
    FAIL() << "a 5-character key was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string() + ":4"), std::string::npos) << e.what();
  }
  std::ofstream(path) << "metadata\n    name = \"x\"\n";
  EXPECT_THROW(read_key_file(path), InputError);  // no public-key at all
  EXPECT_THROW(read_key_file(folder_ / "missing.key"), InputError);
}

TEST_F(KeyFolder, ClientKeysNeedTheSecretFileNotThePublicOne) {
  write_key_files(new_key_pair("server"), folder_);
  write_key_files(new_key_pair("client"), folder_);
  EXPECT_THROW(read_client_keys(folder_ / "client.pub", folder_ / "server.pub"), InputError);
  const CurveClientKeys keys = read_client_keys(folder_ / "client.key", folder_ / "server.pub");
  EXPECT_EQ(keys.server_public_key, read_key_file(folder_ / "server.pub").public_key);
  EXPECT_FALSE(keys.own.secret_key.empty());
}

TEST(KeyName, OnlyFileAndClientSafeNames) {
  EXPECT_NO_THROW(check_key_name("alice@lab-pc_2.rheo"));
  for (const std::string& bad :
       std::vector<std::string>{"", ".hidden", "a/b", "a b", "new\nline", std::string(65, 'a')}) {
    EXPECT_THROW(check_key_name(bad), InputError) << bad;
  }
}

TEST(KeyBytes, Z85OfThe32BytesOfAZapRequest) {
  // The client public key of the CurveZMQ test vectors (zguide, RFC 26's example keys).
  const unsigned char bytes[32] = {0xBB, 0x88, 0x47, 0x1D, 0x65, 0xE2, 0x65, 0x9B, 0x30, 0xC5, 0x5A,
                                   0x53, 0x21, 0xCE, 0xBB, 0x5A, 0xAB, 0x2B, 0x70, 0xA3, 0x98, 0x64,
                                   0x5C, 0x26, 0xDC, 0xA2, 0xB2, 0xFC, 0xB4, 0x3F, 0xC5, 0x18};
  const std::string text =
      z85_from_key_bytes(std::string_view(reinterpret_cast<const char*>(bytes), sizeof bytes));
  EXPECT_EQ(text, "Yne@$w-vo<fVvi]a<NY6T1ed:M$fCG*[IaLV{hID");
  EXPECT_TRUE(is_z85_key(text));
  EXPECT_EQ(z85_from_key_bytes("too short"), "");
}

}  // namespace
}  // namespace meniscus::bus
