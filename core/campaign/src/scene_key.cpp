#include "meniscus/campaign/scene_key.hpp"

#include <sodium.h>

#include <array>
#include <stdexcept>

#include "meniscus/scene/scene_bytes.hpp"

namespace meniscus::campaign {

std::string scene_key(const v1::Scene& scene) {
  if (sodium_init() < 0) throw std::runtime_error("libsodium could not be initialised");
  v1::Scene unnamed = scene;
  unnamed.clear_name();
  const std::string bytes = scene::deterministic_bytes(unnamed);
  std::array<unsigned char, crypto_generichash_BYTES> digest{};
  crypto_generichash(digest.data(), digest.size(),
                     reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), nullptr,
                     0);
  std::array<char, 2 * crypto_generichash_BYTES + 1> hex{};
  sodium_bin2hex(hex.data(), hex.size(), digest.data(), digest.size());
  return std::string(hex.data());
}

}  // namespace meniscus::campaign
