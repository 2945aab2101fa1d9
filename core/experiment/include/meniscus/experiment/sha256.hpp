#pragma once
// SHA-256 (FIPS 180-4, libsodium's) of an export, for provenance: the run records which bytes it
// was read from, as `sha256sum` gives them.
#include <memory>
#include <string>
#include <string_view>

struct crypto_hash_sha256_state;  // libsodium's, kept out of this header

namespace meniscus::experiment {

class Sha256 {
 public:
  Sha256();
  ~Sha256();
  Sha256(Sha256&&) noexcept;
  Sha256& operator=(Sha256&&) noexcept;
  void update(std::string_view bytes);
  // Lower-case hex of the 32-byte digest. Ends the computation: call once.
  std::string hex_digest();

 private:
  std::unique_ptr<crypto_hash_sha256_state> state_;
};

std::string sha256_hex(std::string_view bytes);

}  // namespace meniscus::experiment
