#pragma once
// The engine's checkpoint: a tag with the format's version, the effects it was written with,
// then the state's fields in the order the engine visits them (for_each_checkpoint_field).
#include <string>

#include "meniscus/common/error.hpp"
#include "meniscus/dem/binary_io.hpp"
#include "meniscus/dem/effect_set.hpp"

namespace meniscus::dem {

inline constexpr const char* kCheckpointTag = "meniscus-engine-checkpoint-v1";

// visit_fields(put) calls put(field) for each field in file order.
template <EffectSet E, class VisitFields>
std::string write_checkpoint(VisitFields&& visit_fields) {
  BinaryWriter w;
  w.put_string(kCheckpointTag);
  w.put(E);
  visit_fields([&w](const auto& field) { w.put_field(field); });
  return w.take();
}

// Throws InputError when the bytes are not a checkpoint of this version and effects, or carry
// trailing bytes.
template <EffectSet E, class VisitFields>
void read_checkpoint(const std::string& bytes, VisitFields&& visit_fields) {
  BinaryReader r(bytes);
  if (r.get_string() != kCheckpointTag)
    throw InputError("checkpoint", "not an engine checkpoint of this version");
  if (!(r.get<EffectSet>() == E))
    throw InputError("checkpoint", "the checkpoint was written with other effects");
  visit_fields([&r](auto& field) { r.get_field(field); });
  if (!r.at_end()) throw InputError("checkpoint", "trailing bytes: corrupt checkpoint");
}

}  // namespace meniscus::dem
