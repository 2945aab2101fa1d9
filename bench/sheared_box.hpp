#pragma once
// The benchmark state: a dense dry sheared box at constant volume (phi = 0.615, 50 1/s, Hertz-
// Mindlin, mu = 0.09, d 0.45-0.55 mm, dt = 1e-6 s, skin 0.1 d), the scene that bench/lammps runs
// too. Large boxes are tiled from a prepared small one so that setting up N = 64000 costs seconds;
// tiling one base cell for every size keeps the local state (contacts per grain) the same, so
// that the cost per particle-step measures the engine, not the preparation.
#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "meniscus/dem/effect_set.hpp"
#include "meniscus/dem/engine.hpp"

namespace meniscus::bench {

struct BoxSpec {
  std::uint32_t base_grains = 1000;   // grains of the prepared cell that is tiled
  std::array<int, 3> tiles{1, 1, 1};  // copies along x, y, z: N = base_grains * product
  std::uint32_t grains() const {
    return base_grains * static_cast<std::uint32_t>(tiles[0] * tiles[1] * tiles[2]);
  }
  int threads = 1;
  double solid_fraction = 0.615;
  dem::EffectSet effects{};
};

// The grain counts of the benchmark boxes: tilings of the 1000-grain cell.
inline constexpr std::array<int, 4> kBoxSizes{1000, 4000, 16000, 64000};

// The dry box of n grains tiled from the 1000-grain cell (1x1x1, 2x2x1, 4x2x2, 4x4x4); throws
// std::invalid_argument for another n.
BoxSpec dry_box_of(int n);

// The effect rows of the benchmarks: row 0 is dry; row r > 0 the r-th effect of the list with the
// effects it requires. `label` gets their names joined by '+' ("dry" for row 0).
dem::EffectSet effect_row(std::int64_t row, std::string& label);

dem::EngineParams benchmark_params(const BoxSpec& spec);

// A sheared engine in steady flow (warmed up over a strain of 0.05).
std::unique_ptr<dem::Engine> make_sheared_box(const BoxSpec& spec);

}  // namespace meniscus::bench
