#include "meniscus/dem/packing.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "meniscus/common/constants.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/dem/neighbor_list.hpp"

namespace meniscus::dem {

namespace {

constexpr double kNonOverlappingLimit = 0.35;

// Uniform [0, 1) from the raw engine bits: identical on every standard library.
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

}  // namespace

Packing random_packing(const GrainParams& spec, double solid_fraction, std::uint64_t seed) {
  if (spec.count == 0) throw InputError("grains.count", "must be > 0");
  if (!(solid_fraction > 0 && solid_fraction < 0.9))
    throw InputError("preparation.initial_solid_fraction", "must be in (0, 0.9)");
  std::mt19937_64 rng(seed);
  const double half_width = std::sqrt(3.0) * spec.polydispersity;
  Packing p;
  p.grains.resize(spec.count);
  double volume = 0;
  for (std::uint32_t i = 0; i < spec.count; ++i) {
    const double d = spec.diameter_m * (1.0 + half_width * (2.0 * unit(rng) - 1.0));
    p.grains.radius[i] = 0.5 * d;
    p.grains.mass[i] = spec.density_kg_m3 * kPi * d * d * d / 6.0;
    p.grains.id[i] = i;
    volume += kPi * d * d * d / 6.0;
  }
  const double side = std::cbrt(volume / solid_fraction);
  p.box.length = Vec3(side, side, side);

  if (solid_fraction > kNonOverlappingLimit) {
    for (auto& r : p.grains.position) r = Vec3(unit(rng), unit(rng), unit(rng)) * side;
    return p;
  }
  // Random sequential addition, largest grains first, checked against a coarse cell grid.
  std::vector<std::uint32_t> order(spec.count);
  for (std::uint32_t i = 0; i < spec.count; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return p.grains.radius[a] > p.grains.radius[b];
  });
  const double d_max = 2.0 * p.grains.radius[order.front()];
  const int cells = std::max(1, static_cast<int>(side / d_max));
  const double cell = side / cells;
  std::vector<std::vector<std::uint32_t>> grid(static_cast<std::size_t>(cells) * cells * cells);
  auto cell_of = [&](const Vec3& r, int a) {
    return std::min(cells - 1, static_cast<int>(r[a] / cell));
  };
  auto index = [&](int x, int y, int z) {
    auto w = [&](int v) { return ((v % cells) + cells) % cells; };
    return (static_cast<std::size_t>(w(z)) * cells + w(y)) * cells + w(x);
  };
  for (std::uint32_t i : order) {
    bool placed = false;
    for (int attempt = 0; attempt < 100000 && !placed; ++attempt) {
      const Vec3 r = Vec3(unit(rng), unit(rng), unit(rng)) * side;
      const int cx = cell_of(r, 0), cy = cell_of(r, 1), cz = cell_of(r, 2);
      bool free = true;
      for (int dx = -1; dx <= 1 && free; ++dx)
        for (int dy = -1; dy <= 1 && free; ++dy)
          for (int dz = -1; dz <= 1 && free; ++dz)
            for (std::uint32_t j : grid[index(cx + dx, cy + dy, cz + dz)]) {
              const double reach = p.grains.radius[i] + p.grains.radius[j];
              if (p.box.minimum_image(r - p.grains.position[j]).squaredNorm() < reach * reach) {
                free = false;
                break;
              }
            }
      if (free) {
        p.grains.position[i] = r;
        grid[index(cx, cy, cz)].push_back(i);
        placed = true;
      }
    }
    if (!placed)
      throw InputError("preparation.initial_solid_fraction",
                       "could not place the grains without overlap; use a looser start");
  }
  return p;
}

}  // namespace meniscus::dem
