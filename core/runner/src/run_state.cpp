#include "run_state.hpp"

#include <stdexcept>

#include "meniscus/common/error.hpp"
#include "meniscus/dem/binary_io.hpp"

namespace meniscus::runner {

namespace {
// v2 adds the (possibly extended) target of sheared steps; v1 checkpoints still load.
constexpr const char* kMagic = "meniscus-run-checkpoint-v2";
constexpr const char* kMagicV1 = "meniscus-run-checkpoint-v1";

// The run's fields in file order (between the scene and the engine), each with the format
// version that added it.
template <class State, class Visit>
void for_each_field(State& s, Visit&& visit) {
  const auto since_v1 = [&visit](auto&... fields) { (visit(fields, 1), ...); };
  since_v1(s.shearing, s.prep_steps, s.shear_steps, s.prep_wall_s, s.shear_wall_s, s.cpu_s,
           s.preparation_solid_fraction, s.max_overlap_over_d, s.stored_energy_at_shear_start_j);
  visit(s.target_shear_steps, 2);
  since_v1(s.series, s.extras);
}
}  // namespace

std::string save_run_state(const std::string& scene_bytes, const RunState& s,
                           const std::string& engine_bytes) {
  dem::BinaryWriter w;
  w.put_string(kMagic);
  w.put_string(scene_bytes);
  for_each_field(s, [&w](const auto& field, int) { w.put_field(field); });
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
    const int version = magic == kMagic ? 2 : 1;
    for_each_field(s, [&r, version](auto& field, int since) {
      if (since <= version)
        r.get_field(field);
      else
        field = {};  // target_shear_steps 0 in v1: the plan's
    });
    engine_bytes = r.get_string();
    if (!r.at_end()) throw InputError("checkpoint", "trailing bytes: corrupt checkpoint");
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const InputError*>(&e)) throw;
    throw InputError("checkpoint", e.what());
  }
}

}  // namespace meniscus::runner
