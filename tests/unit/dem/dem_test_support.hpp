#pragma once
// Small helpers shared by the DEM unit tests: a fixed (non-deforming) periodic box holding grains
// placed by hand, and lookups by grain id (the engine reorders grains for locality).
#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>

#include "meniscus/common/constants.hpp"
#include "meniscus/dem/engine.hpp"
#include "meniscus/dem/params.hpp"
#include "meniscus/dem/particles.hpp"
#include "meniscus/dem/shear_box.hpp"

namespace meniscus::dem::testing {

struct FixedBoxMaterial {
  double diameter_m = 1e-3;
  double density_kg_m3 = 1000;
  double young_modulus_pa = 1e7;
  double poisson_ratio = 0.3;
  double friction = 0;
  double damping_ratio = 0;
};

// A fixed box: constant-volume mode, shear phase, zero shear rate (the engine then neither moves
// nor deforms the cell). normal_stress_pa is only a scale there (it must be > 0).
inline EngineParams fixed_box_params(std::uint32_t count, const FixedBoxMaterial& m, double dt,
                                     double skin_m) {
  EngineParams p;
  p.grains.count = count;
  p.grains.diameter_m = m.diameter_m;
  p.grains.polydispersity = 0;
  p.grains.density_kg_m3 = m.density_kg_m3;
  p.contact.young_modulus_pa = m.young_modulus_pa;
  p.contact.poisson_ratio = m.poisson_ratio;
  p.contact.friction = m.friction;
  p.contact.damping_ratio = m.damping_ratio;
  p.shear.mode = CellMode::kVolume;
  p.shear.shear_rate_per_s = 0;
  p.shear.normal_stress_pa = 1.0;
  p.shear.solid_fraction = 0;
  p.integration.timestep_s = dt;
  p.integration.skin_m = skin_m;
  p.integration.threads = 1;
  return p;
}

// `count` grains of 1 mm +- 10 % (polydisperse: unequal R* and m*) and 1000 kg/m^3.
inline GrainParams millimetre_grains(std::uint32_t count) {
  GrainParams spec;
  spec.count = count;
  spec.diameter_m = 1e-3;
  spec.polydispersity = 0.1;
  spec.density_kg_m3 = 1000;
  return spec;
}

inline std::unique_ptr<Engine> make_fixed_engine(const EngineParams& params, Particles grains,
                                                 const ShearBox& box) {
  auto engine = make_engine(params, std::move(grains), box);
  engine->set_phase(Phase::kShear);
  engine->set_shear_rate(0);
  return engine;
}

inline double sphere_mass(double radius, double density) {
  return density * 4.0 / 3.0 * kPi * radius * radius * radius;
}

inline std::size_t index_of_id(const Particles& p, std::uint32_t id) {
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.id[i] == id) return i;
  throw std::logic_error("no grain with that id");
}

}  // namespace meniscus::dem::testing
