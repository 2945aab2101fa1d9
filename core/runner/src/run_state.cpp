#include "run_state.hpp"

#include <sodium.h>

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string_view>

#include "meniscus/common/error.hpp"
#include "meniscus/dem/binary_io.hpp"

namespace meniscus::runner {

namespace {
// v4 adds the morphology samples; v3 ends with a checksum of everything before it; v2 adds the
// (possibly extended) target of sheared steps. v1 and v2 checkpoints, which have no checksum, still
// load as they are.
constexpr std::string_view kMagic = "meniscus-run-checkpoint-v4";
// The magic of each format version, v1 first: version = index + 1.
constexpr std::array<std::string_view, 4> kMagics = {"meniscus-run-checkpoint-v1",
                                                     "meniscus-run-checkpoint-v2",
                                                     "meniscus-run-checkpoint-v3", kMagic};

using Checksum = std::array<unsigned char, crypto_generichash_BYTES>;
// The checksum's place at the end: its length (as put_string writes it), then its bytes.
constexpr std::size_t kChecksumTrailer = sizeof(std::uint64_t) + crypto_generichash_BYTES;

// BLAKE2b-256 (libsodium): catches a checkpoint damaged on disk or in the database, which would
// otherwise load and fail later as a numerical failure.
std::string checksum_of(const char* bytes, std::size_t size) {
  if (sodium_init() < 0) throw std::runtime_error("libsodium could not be initialised");
  Checksum digest{};
  crypto_generichash(digest.data(), digest.size(), reinterpret_cast<const unsigned char*>(bytes),
                     size, nullptr, 0);
  return std::string(reinterpret_cast<const char*>(digest.data()), digest.size());
}

bool checksum_matches(const std::string& checkpoint) {
  if (checkpoint.size() < kChecksumTrailer) return false;
  const std::size_t body = checkpoint.size() - kChecksumTrailer;
  const std::string stored = checkpoint.substr(body + sizeof(std::uint64_t));
  std::uint64_t length = 0;
  checkpoint.copy(reinterpret_cast<char*>(&length), sizeof length, body);
  return length == crypto_generichash_BYTES && stored == checksum_of(checkpoint.data(), body);
}

// The run's fields in file order (between the scene and the engine), each with the format
// version that added it.
template <class State, class Visit>
void for_each_field(State& s, Visit&& visit) {
  const auto since_v1 = [&visit](auto&... fields) { (visit(fields, 1), ...); };
  since_v1(s.shearing, s.prep_steps, s.shear_steps, s.prep_wall_s, s.shear_wall_s, s.cpu_s,
           s.preparation_solid_fraction, s.max_overlap_over_d, s.stored_energy_at_shear_start_j);
  visit(s.target_shear_steps, 2);
  since_v1(s.series, s.extras);
  visit(s.morphology, 4);
}

// 0 for no known format.
int version_of(const std::string& magic) {
  const auto known = std::find(kMagics.begin(), kMagics.end(), magic);
  return known == kMagics.end() ? 0 : static_cast<int>(known - kMagics.begin()) + 1;
}

// The magic string, or "" when the bytes do not even start like a checkpoint.
std::string magic_of(const std::string& checkpoint) {
  try {
    dem::BinaryReader r(checkpoint);
    return r.get_string();
  } catch (const std::runtime_error&) {
    return "";
  }
}
}  // namespace

std::string save_run_state(const std::string& scene_bytes, const RunState& s,
                           const std::string& engine_bytes) {
  dem::BinaryWriter w;
  w.put_string(std::string(kMagic));
  w.put_string(scene_bytes);
  for_each_field(s, [&w](const auto& field, int) { w.put_field(field); });
  w.put_string(engine_bytes);
  w.put_string(checksum_of(w.bytes().data(), w.bytes().size()));
  return w.take();
}

void load_run_state(const std::string& checkpoint, const std::string& scene_bytes, RunState& s,
                    std::string& engine_bytes) {
  const int version = version_of(magic_of(checkpoint));
  if (version == 0) throw InputError("checkpoint", "not a run checkpoint, or a corrupt one");
  if (version >= 3 && !checksum_matches(checkpoint))
    throw InputError("checkpoint", "corrupt: its checksum does not match its contents");
  try {
    dem::BinaryReader r(checkpoint);
    r.get_string();  // the magic
    if (r.get_string() != scene_bytes)
      throw InputError("checkpoint", "the checkpoint belongs to another scene");
    for_each_field(s, [&r, version](auto& field, int since) {
      if (since <= version)
        r.get_field(field);
      else
        field = {};  // target_shear_steps 0 in v1: the plan's; no morphology before v4
    });
    engine_bytes = r.get_string();
    if (version >= 3) r.get_string();  // the checksum, checked above
    if (!r.at_end()) throw InputError("checkpoint", "trailing bytes: corrupt checkpoint");
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const InputError*>(&e)) throw;
    throw InputError("checkpoint", e.what());
  }
}

}  // namespace meniscus::runner
