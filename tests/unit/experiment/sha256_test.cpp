// SHA-256 against the test vectors of FIPS 180-2 (appendix B) and NIST's example values:
// the provenance hash a run records must be the one `sha256sum` gives for the same file.
#include <gtest/gtest.h>

#include <string>

#include "meniscus/experiment/sha256.hpp"

namespace meniscus::experiment {
namespace {

TEST(Sha256, EmptyInput) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST(Sha256, OneBlockMessage) {  // FIPS 180-2 B.1
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(Sha256, TwoBlockMessage) {  // FIPS 180-2 B.2: 448 bits, padding spills into a second block
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(Sha256, OneMillionTimesA) {  // FIPS 180-2 B.3
  EXPECT_EQ(sha256_hex(std::string(1'000'000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

// A followed file is hashed piece by piece as it grows: any split gives the one-shot digest,
// including pieces that end exactly on, just before and just after a 64-byte block.
TEST(Sha256, PieceByPieceEqualsOneShot) {
  std::string bytes;
  for (int i = 0; i < 1000; ++i) bytes += static_cast<char>((i * 131 + 7) % 256);
  const std::string whole = sha256_hex(bytes);
  for (std::size_t piece : {1u, 55u, 56u, 63u, 64u, 65u, 127u, 999u}) {
    SCOPED_TRACE(piece);
    Sha256 hash;
    for (std::size_t at = 0; at < bytes.size(); at += piece)
      hash.update(std::string_view(bytes).substr(at, piece));
    EXPECT_EQ(hash.hex_digest(), whole);
  }
}

}  // namespace
}  // namespace meniscus::experiment
