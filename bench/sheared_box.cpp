#include "sheared_box.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>

#include "meniscus/common/constants.hpp"
#include "meniscus/common/control_formulas.hpp"
#include "meniscus/dem/capillary.hpp"
#include "meniscus/dem/packing.hpp"
#include "meniscus/dem/restitution.hpp"

namespace meniscus::bench {

BoxSpec dry_box_of(int n) {
  BoxSpec spec;
  spec.base_grains = 1000;
  if (n == 4000) spec.tiles = {2, 2, 1};
  if (n == 16000) spec.tiles = {4, 2, 2};
  if (n == 64000) spec.tiles = {4, 4, 4};
  if (spec.grains() != static_cast<std::uint32_t>(n))
    throw std::invalid_argument("N must be 1000, 4000, 16000 or 64000 (tilings of the base cell)");
  return spec;
}

dem::EffectSet effect_row(std::int64_t row, std::string& label) {
  using dem::Effects;
  using dem::EffectSet;
  EffectSet set;
  label = "dry";
  std::int64_t r = 0;
  Effects::for_each([&]<class Fx>() {
    if (++r != row) return;
    set.effects |= EffectSet::bit<Fx>();
    Fx::Requires::for_each([&]<class Needed>() { set.effects |= EffectSet::bit<Needed>(); });
  });
  if (row == 0) return set;
  label.clear();
  Effects::for_each([&]<class Fx>() {
    if (!set.has<Fx>()) return;
    if (!label.empty()) label += '+';
    label += Fx::kName;
  });
  return set;
}

dem::EngineParams benchmark_params(const BoxSpec& spec) {
  dem::EngineParams p;
  p.grains = {spec.grains(), 0.0005, 0.0, 1050};
  p.grains.polydispersity = 0.2 / std::sqrt(12.0);  // uniform in [0.45, 0.55] mm
  p.contact.young_modulus_pa = 1.14e8;              // kappa ~ 1e4 at ~130 Pa
  p.contact.poisson_ratio = 0.35;
  p.contact.friction = 0.09;
  p.contact.damping_ratio = dem::hertz_damping_ratio(0.5);
  p.shear.mode = dem::CellMode::kVolume;
  p.shear.shear_rate_per_s = 50;
  p.shear.solid_fraction = spec.solid_fraction;
  p.shear.normal_stress_pa = 1000;  // scale of the preparation's compression rate only
  p.integration.timestep_s = 1e-6;
  p.integration.skin_m = 0.1 * 0.0005;
  p.integration.threads = spec.threads;
  if (spec.effects.has<dem::Capillary>()) {
    const double d = 0.0005;
    // The lab's silicone oil at 3 degrees, liquid content 0.03 shared by 6 bridges per grain.
    p.effects.get<dem::Capillary>() = dem::CapillaryParams{
        0.0206, 3 * kPi / 180, formulas::bridge_volume(0.03, d, 6), dem::CapillaryLaw::kMaugis};
  }
  if (spec.effects.has<dem::ViscousBridge>())
    p.effects.get<dem::ViscousBridge>() = dem::ViscousBridgeParams{0.05, 5e-7};
  if (spec.effects.has<dem::RollingResistance>())
    p.effects.get<dem::RollingResistance>() = dem::RollingParams{0.05};
  return p;
}

namespace {

// Compress the base cell to the target solid fraction and shear it a little.
dem::Packing prepared_base(const BoxSpec& spec) {
  BoxSpec base = spec;
  base.tiles = {1, 1, 1};
  dem::EngineParams p = benchmark_params(base);
  dem::Packing start = dem::random_packing(p.grains, 0.3, 7);
  auto engine = dem::make_engine(p, std::move(start.grains), start.box);
  engine->set_phase(dem::Phase::kPreparation);
  while (engine->measure().solid_fraction < spec.solid_fraction * (1 - 1e-9)) engine->advance(200);
  engine->advance(2000);
  // Shear to a strain of L_x / L_y (one full turn of the image offset, so that the cell still
  // tiles seamlessly): the state of steady flow, as bench/lammps/sheared_box.in times it.
  engine->set_phase(dem::Phase::kShear);
  engine->set_shear_rate(50);
  const dem::ShearBox cell = engine->box();
  const double turn = cell.length.x() / cell.length.y();
  engine->advance(static_cast<std::uint64_t>(std::llround(turn / (50 * 1e-6))));
  return {engine->particles(), engine->box()};
}

}  // namespace

std::unique_ptr<dem::Engine> make_sheared_box_uncached(const BoxSpec& spec);

// With MENISCUS_BENCH_CACHE=DIR the warmed-up state is kept there as an engine checkpoint, so a
// rerun (or a run under valgrind) skips the preparation.
namespace {

// One digit per effect of the list, 1 when on (the cache file's name).
std::string effect_digits(dem::EffectSet effects) {
  std::string digits;
  dem::Effects::for_each([&]<class Fx>() { digits += effects.has<Fx>() ? '1' : '0'; });
  return digits;
}

}  // namespace

std::unique_ptr<dem::Engine> make_sheared_box(const BoxSpec& spec) {
  const char* cache = std::getenv("MENISCUS_BENCH_CACHE");
  if (!cache) return make_sheared_box_uncached(spec);
  const std::string path = std::string(cache) + "/box-" + std::to_string(spec.base_grains) + "x" +
                           std::to_string(spec.tiles[0]) + std::to_string(spec.tiles[1]) +
                           std::to_string(spec.tiles[2]) + "-phi" +
                           std::to_string(spec.solid_fraction) + "-fx" +
                           effect_digits(spec.effects) + ".bin";
  if (std::ifstream in(path, std::ios::binary); in) {
    std::ostringstream bytes;
    bytes << in.rdbuf();
    const dem::EngineParams params = benchmark_params(spec);
    dem::Packing shape = dem::random_packing(params.grains, 0.3, 7);
    auto engine = dem::make_engine(params, std::move(shape.grains), shape.box);
    engine->load(bytes.str());
    return engine;
  }
  auto engine = make_sheared_box_uncached(spec);
  std::ofstream(path, std::ios::binary) << engine->save();
  return engine;
}

std::unique_ptr<dem::Engine> make_sheared_box_uncached(const BoxSpec& spec) {
  dem::Packing base = prepared_base(spec);
  base.box.shear_offset = 0;  // one full turn (round-off apart): the base cell tiles seamlessly
  base.box.strain_rate.setZero();
  const auto [kx, ky, kz] = spec.tiles;
  const std::size_t n0 = base.grains.size();
  dem::Particles tiled;
  tiled.resize(spec.grains());
  std::size_t at = 0;
  for (int ix = 0; ix < kx; ++ix)
    for (int iy = 0; iy < ky; ++iy)
      for (int iz = 0; iz < kz; ++iz)
        for (std::size_t i = 0; i < n0; ++i, ++at) {
          const dem::Vec3 shift(ix * base.box.length.x(), iy * base.box.length.y(),
                                iz * base.box.length.z());
          tiled.position[at] = base.grains.position[i] + shift;
          tiled.velocity[at] = base.grains.velocity[i];
          tiled.radius[at] = base.grains.radius[i];
          tiled.mass[at] = base.grains.mass[i];
          tiled.id[at] = static_cast<std::uint32_t>(at);
        }
  dem::ShearBox box = base.box;
  box.length = box.length.cwiseProduct(dem::Vec3(kx, ky, kz));
  auto engine = dem::make_engine(benchmark_params(spec), std::move(tiled), box);
  engine->set_phase(dem::Phase::kShear);
  engine->set_shear_rate(50);
  const auto warm_steps = static_cast<std::uint64_t>(0.05 / (50 * 1e-6));
  engine->advance(warm_steps);
  return engine;
}

}  // namespace meniscus::bench
