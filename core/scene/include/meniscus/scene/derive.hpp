#pragma once
// From a scene to what the engine runs: validation with messages that name the field, and the
// derived numbers (physics.md sections 1 and 5): I <-> shear rate, P* <-> sigma_n, kappa <-> E,
// the bridge volume, F0, D0 and the time step.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "meniscus/dem/params.hpp"
#include "meniscus/v1/scene.pb.h"

namespace meniscus::scene {

// Largest timestep_fraction accepted. Velocity Verlet is stable for omega dt < 2; a grain with
// ~6 contacts of stiffness k_ref oscillates at omega ~ sqrt(12 k_ref / m), and Hertz contacts
// stiffen beyond k_ref in collisions and deep overlaps: 0.25 keeps a factor ~2 of margin.
inline constexpr double kMaxTimestepFraction = 0.25;

struct RunPlan {
  dem::EngineParams engine;
  std::string name;
  // The state, all four always known (physics.md section 1).
  double inertial_number = 0;
  double shear_rate_per_s = 0;
  double normal_stress_pa = 0;
  std::optional<double> reduced_pressure;  // wet only
  bool constant_volume = false;
  double kappa = 0;
  double timestep_s = 0;
  double timestep_fraction = 0;
  double reference_stiffness_n_m = 0;  // k_ref
  std::optional<double> capillary_force_n;  // F0 for the mean diameter
  std::optional<double> rupture_distance_m;
  double strain = 0;
  double sample_every_strain = 0;
  double checkpoint_every_strain = 0;
  std::uint64_t seed = 1;
  double preparation_max_time_s = 0;
  double inertial_time_s = 0;  // d sqrt(rho / sigma_n)
  bool morphology = false;     // output.morphology: the liquid's clusters at every sample
};

// Throws meniscus::InputError naming the field and the reason.
RunPlan plan_run(const meniscus::v1::Scene& scene, int threads);

}  // namespace meniscus::scene
