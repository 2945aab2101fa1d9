#pragma once
// The engine's public face: a sheared periodic cell of grains, advanced step by step.
// make_engine() picks, once per run, the instantiation compiled for the enabled effects.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "meniscus/dem/effect_set.hpp"
#include "meniscus/dem/params.hpp"
#include "meniscus/dem/particles.hpp"
#include "meniscus/dem/shear_box.hpp"
#include "meniscus/dem/types.hpp"

namespace meniscus::dem {

enum class Phase : std::uint8_t {
  kPreparation,  // isotropic compression to the target stress (or solid fraction), no shear
  kShear,        // imposed shear rate, L_y controlled (pressure mode) or fixed (volume mode)
};

// Measurements (physics.md section 5). Stresses are compressive-positive, averaged over the steps
// since the last reset_averages(); the rest is the state after the last step.
struct Measurement {
  Tensor3 stress_pa;                     // (1/V) [sum f_ij (x) r_ij + sum m u (x) u], step average
  double mu_eff = 0;                     // -sigma_xy / sigma_yy of the averaged stress
  double solid_fraction = 0;             // sum V_grain / V_cell
  double coordination = 0;               // 2 contacts / N
  double coordination_non_rattlers = 0;  // same without grains with fewer than 2 contacts
  double bridges_per_grain = 0;          // 2 bridges / N (wet only)
  double pairs_per_grain = 0;            // neighbour-list pairs / N
  double max_overlap_over_d = 0;         // largest overlap since reset, over the mean diameter
  double kinetic_energy_j = 0;           // of the fluctuations, translational + rotational
  Vec3 cell_length_m{0, 0, 0};
  std::uint64_t steps_averaged = 0;
};

// Energies of the grains (fluctuations) and of their contacts, and, with the energy audit compiled
// in, the work the deforming cell has done on them and what the contacts dissipated, both summed
// over the sheared phase. Balance: boundary work = dissipated + change of stored.
struct EnergyReport {
  double kinetic_j = 0;             // translational (u) + rotational
  double elastic_normal_j = 0;      // Hertz, 8/15 E* sqrt(R*) delta^(5/2) = 2/5 F_H delta
  double elastic_tangential_j = 0;  // Mindlin springs, |F_t|^2 / (2 k_t)
  double capillary_j = 0;           // bonded bridges, zero at rupture
  double boundary_work_j = 0;       // -V sigma : G dt, summed
  double dissipated_j = 0;          // damping, sliding, bridge formation, viscous, summed
  bool audited = false;             // boundary_work_j and dissipated_j are meaningful
  double stored_j() const {
    return kinetic_j + elastic_normal_j + elastic_tangential_j + capillary_j;
  }
};

// A liquid bridge between two grains (bonded, not yet ruptured), as the liquid's morphology reads
// it: the grains (i < j by list order), the unit vector from grain i's centre to grain j's
// (nearest image) and the surface gap (negative while the grains touch).
struct LiquidBridge {
  std::uint32_t grain_i = 0;
  std::uint32_t grain_j = 0;
  Vec3 direction_ij{1, 0, 0};
  double gap_m = 0;
};

// Where the engine stands in time.
struct Clock {
  std::uint64_t step = 0;
  double time_s = 0;
  double strain = 0;  // accumulated shear strain, integral of gamma_dot dt
};

class Engine {
 public:
  virtual ~Engine() = default;

  // Advances n steps. Throws meniscus::NumericalError if the state stops being finite or an
  // overlap exceeds the grain radius (the message says what and at which step).
  virtual void advance(std::uint64_t steps) = 0;

  virtual void set_phase(Phase phase) = 0;
  virtual Phase phase() const = 0;
  virtual void set_shear_rate(double shear_rate_per_s) = 0;

  virtual Measurement measure() const = 0;
  virtual EnergyReport energy() const = 0;
  // The bridges after the last step; empty without the capillary effect. Costs a pass over the
  // pairs: for samples, not for every step.
  virtual std::vector<LiquidBridge> liquid_bridges() const = 0;
  virtual void reset_averages() = 0;

  virtual const Clock& clock() const = 0;
  virtual const ShearBox& box() const = 0;
  virtual const Particles& particles() const = 0;
  virtual const EngineParams& params() const = 0;
  virtual EffectSet effects() const = 0;
  virtual std::vector<std::string> effect_names() const = 0;
  // Range of the neighbour search beyond contact (D0 when wet, else 0) [m].
  virtual double interaction_range_m() const = 0;

  // Complete state as bytes; load() of those bytes into an engine made from the same params
  // continues the same trajectory bit for bit.
  virtual std::string save() const = 0;
  virtual void load(const std::string& bytes) = 0;
};

// Throws meniscus::InputError when the effect combination is not in the table. energy_audit
// selects the instantiation that books dissipation (slower; for checks, not production).
std::unique_ptr<Engine> make_engine(const EngineParams& params, Particles grains, ShearBox box,
                                    bool energy_audit = false);

// The supported combinations, for documentation and tests.
std::vector<EffectSet> supported_effect_sets();

// The names of the effects in the list (effects.hpp), in order.
std::vector<std::string_view> effect_names_in_list();

// Throws meniscus::InputError("effects.<name>", "requires the <other> effect (add
// effects.<other>)") for the first effect that `enabled(name)` says is on and that lacks an
// effect it requires (a scene's validation, before its blocks are converted).
void check_requirements(const std::function<bool(std::string_view)>& enabled);

}  // namespace meniscus::dem
