#include "meniscus/campaign/scene_key.hpp"

#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/io/zero_copy_stream_impl_lite.h>
#include <sodium.h>

#include <array>
#include <stdexcept>

namespace meniscus::campaign {
namespace {

std::string deterministic_bytes(const v1::Scene& scene) {
  std::string bytes;
  {
    google::protobuf::io::StringOutputStream stream(&bytes);
    google::protobuf::io::CodedOutputStream coded(&stream);
    coded.SetSerializationDeterministic(true);
    scene.SerializeToCodedStream(&coded);
  }
  return bytes;
}

}  // namespace

std::string scene_key(const v1::Scene& scene) {
  if (sodium_init() < 0) throw std::runtime_error("libsodium could not be initialised");
  v1::Scene unnamed = scene;
  unnamed.clear_name();
  const std::string bytes = deterministic_bytes(unnamed);
  std::array<unsigned char, crypto_generichash_BYTES> digest{};
  crypto_generichash(digest.data(), digest.size(),
                     reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), nullptr,
                     0);
  std::array<char, 2 * crypto_generichash_BYTES + 1> hex{};
  sodium_bin2hex(hex.data(), hex.size(), digest.data(), digest.size());
  return std::string(hex.data());
}

}  // namespace meniscus::campaign
