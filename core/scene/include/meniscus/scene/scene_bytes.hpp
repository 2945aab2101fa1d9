#pragma once
// A scene's deterministic protobuf bytes: equal scenes give equal bytes, so they can key a
// checkpoint (core/runner) or a stored state (core/campaign).
#include <string>

#include "meniscus/v1/scene.pb.h"

namespace meniscus::scene {

std::string deterministic_bytes(const v1::Scene& scene);

}  // namespace meniscus::scene
