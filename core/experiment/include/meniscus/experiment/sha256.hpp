#pragma once
// SHA-256 (FIPS 180-4) of an export, for provenance: the run records which bytes it was read from.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace meniscus::experiment {

class Sha256 {
 public:
  Sha256();
  void update(std::string_view bytes);
  // Lower-case hex of the 32-byte digest. Ends the computation: call once.
  std::string hex_digest();

 private:
  void compress(const unsigned char* chunk);

  std::array<std::uint32_t, 8> state_;
  std::array<unsigned char, 64> buffer_{};
  std::size_t buffered_ = 0;
  std::uint64_t total_bytes_ = 0;
};

std::string sha256_hex(std::string_view bytes);

}  // namespace meniscus::experiment
