#pragma once
// The reuse key of a scene: a state already computed with the same scene is reused, not rerun.
#include <string>

#include "meniscus/v1/scene.pb.h"

namespace meniscus::campaign {

// Lower-case hex of the BLAKE2b-256 hash (libsodium) of the scene's deterministic protobuf bytes,
// its name left out (a label: two campaigns naming the same state differently share it). Give
// the scene that runs, its accuracy target resolved into knobs (campaign_quote.hpp does), so that
// a target and the knobs it resolves to share one key. Any other field changes the key, including
// a default written explicitly (run.timestep_fraction 0.05 given or not).
std::string scene_key(const v1::Scene& scene);

}  // namespace meniscus::campaign
