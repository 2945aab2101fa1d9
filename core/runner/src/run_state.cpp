#include "run_state.hpp"

#include <stdexcept>

#include "meniscus/common/error.hpp"
#include "meniscus/dem/binary_io.hpp"

namespace meniscus::runner {

namespace {
// v2 adds the (possibly extended) target of sheared steps; v1 checkpoints still load.
constexpr const char* kMagic = "meniscus-run-checkpoint-v2";
constexpr const char* kMagicV1 = "meniscus-run-checkpoint-v1";
}  // namespace

std::string save_run_state(const std::string& scene_bytes, const RunState& s,
                           const std::string& engine_bytes) {
  dem::BinaryWriter w;
  w.put_string(kMagic);
  w.put_string(scene_bytes);
  w.put(s.shearing);
  w.put(s.prep_steps);
  w.put(s.shear_steps);
  w.put(s.prep_wall_s);
  w.put(s.shear_wall_s);
  w.put(s.cpu_s);
  w.put(s.preparation_solid_fraction);
  w.put(s.max_overlap_over_d);
  w.put(s.stored_energy_at_shear_start_j);
  w.put(s.target_shear_steps);
  w.put_vector(s.series);
  w.put_vector(s.extras);
  w.put_string(engine_bytes);
  return w.take();
}

void load_run_state(const std::string& checkpoint, const std::string& scene_bytes, RunState& s,
                    std::string& engine_bytes) {
  try {
    dem::BinaryReader r(checkpoint);
    const std::string magic = r.get_string();
    if (magic != kMagic && magic != kMagicV1)
      throw InputError("checkpoint", "not a run checkpoint");
    if (r.get_string() != scene_bytes)
      throw InputError("checkpoint", "the checkpoint belongs to another scene");
    s.shearing = r.get<bool>();
    s.prep_steps = r.get<std::uint64_t>();
    s.shear_steps = r.get<std::uint64_t>();
    s.prep_wall_s = r.get<double>();
    s.shear_wall_s = r.get<double>();
    s.cpu_s = r.get<double>();
    s.preparation_solid_fraction = r.get<double>();
    s.max_overlap_over_d = r.get<double>();
    s.stored_energy_at_shear_start_j = r.get<double>();
    s.target_shear_steps = magic == kMagic ? r.get<std::uint64_t>() : 0;
    r.get_vector(s.series);
    r.get_vector(s.extras);
    engine_bytes = r.get_string();
    if (!r.at_end()) throw InputError("checkpoint", "trailing bytes: corrupt checkpoint");
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const InputError*>(&e)) throw;
    throw InputError("checkpoint", e.what());
  }
}

}  // namespace meniscus::runner
