#pragma once
// The random initial state a run starts from: sizes drawn from the scene's distribution and
// positions placed at random in a cubic cell at a chosen (loose) solid fraction.
#include <cstdint>

#include "meniscus/dem/params.hpp"
#include "meniscus/dem/particles.hpp"
#include "meniscus/dem/shear_box.hpp"

namespace meniscus::dem {

struct Packing {
  Particles grains;
  ShearBox box;
};

// Diameters uniform in [d (1 - sqrt(3) p), d (1 + sqrt(3) p)] (relative standard deviation p).
// Below a solid fraction of 0.35 grains are placed without overlap (random sequential addition);
// above it, at random with overlaps, which the preparation then pushes apart. Deterministic for a
// given seed on a given platform.
Packing random_packing(const GrainParams& grains, double solid_fraction, std::uint64_t seed);

}  // namespace meniscus::dem
