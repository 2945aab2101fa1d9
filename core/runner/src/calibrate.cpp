#include "meniscus/runner/calibrate.hpp"

#include <chrono>

#include "meniscus/accuracy/calibration.hpp"
#include "meniscus/accuracy/model.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/runner/runner.hpp"

namespace meniscus::runner {
namespace {

// 1000 grains sheared over strain 0.4 at I = 0.02, at the timestep fraction and stiffness that
// accuracy targets resolve to (0.2, kappa 1e3): the cost per particle-step depends on them (a
// wet step costs 205 us there against 145 us at 0.05 and 1e4) and the model's costs carry no
// such term, so the benchmark must measure where the quotes will be used. About a second of CPU
// per run on a current core.
constexpr unsigned kParticles = 1000;
constexpr double kStrain = 0.4;
constexpr double kInertialNumber = 0.02;

// The quick scenes' polystyrene beads in silicone oil (examples/scenes/wet-quick.json).
v1::Scene base_scene() {
  v1::Scene scene;
  scene.set_name("cost calibration");
  auto& grains = *scene.mutable_grains();
  grains.set_count(kParticles);
  grains.set_diameter_m(0.0005);
  grains.set_polydispersity(0.05);
  grains.set_density_kg_m3(1050);
  auto& material = *scene.mutable_material();
  material.set_young_modulus_pa(3.4e9);
  material.set_poisson_ratio(0.35);
  material.set_friction(0.09);
  material.set_restitution(0.5);
  material.set_stiffness_level(1e3);
  scene.mutable_shear()->set_inertial_number(kInertialNumber);
  scene.mutable_shear()->set_normal_stress_pa(129.4);
  auto& run = *scene.mutable_run();
  run.set_strain(kStrain);
  run.set_timestep_fraction(0.2);
  run.set_seed(1);
  run.set_sample_every_strain(kStrain / 10);
  return scene;
}

void make_wet(v1::Scene& scene) {
  auto& capillary = *scene.mutable_effects()->mutable_capillary();
  capillary.set_surface_tension_n_m(0.0206);
  capillary.set_contact_angle_deg(3);
  capillary.set_liquid_content(0.03);
  // P* = 1 at the dry scenes' sigma_n for these beads (physics.md section 1).
  scene.mutable_shear()->clear_normal_stress_pa();
  scene.mutable_shear()->set_reduced_pressure(1.0);
}

double measured_cpu_s(const v1::Scene& scene, const std::function<bool()>& stop_requested) {
  RunOptions options;
  options.threads = 1;
  if (stop_requested) {
    options.poll_control = [&stop_requested] {
      return stop_requested() ? Control::kCancel : Control::kContinue;
    };
  }
  const RunResult result = run_scene(scene, options);
  if (result.summary.status() == "cancelled") throw CalibrationStopped();
  if (result.summary.status() != "ok")
    throw NumericalError("cost calibration run " + scene.name() + ": " + result.summary.status());
  return result.summary.cpu_s();
}

}  // namespace

std::vector<CalibrationScene> calibration_scenes() {
  std::vector<CalibrationScene> scenes;
  v1::Scene dry = base_scene();
  scenes.push_back({"dry", dry});
  v1::Scene wet = dry;
  make_wet(wet);
  scenes.push_back({"capillary", wet});
  v1::Scene viscous = wet;
  viscous.mutable_effects()->mutable_viscous_bridge()->set_viscosity_pa_s(0.05);
  scenes.push_back({"capillary + viscous bridge", viscous});
  v1::Scene rolling = dry;
  rolling.mutable_effects()->mutable_rolling_resistance()->set_coefficient(0.05);
  scenes.push_back({"rolling resistance", rolling});
  for (auto& s : scenes) s.scene.set_name("cost calibration: " + s.label);
  return scenes;
}

v1::CostCalibration calibration_from_measurements(const v1::CostAndErrorModel& reference,
                                                  const std::vector<CalibrationScene>& scenes,
                                                  const std::vector<double>& measured_cpu_s) {
  if (scenes.size() != 4 || measured_cpu_s.size() != 4)
    throw InputError("calibration", "needs the four benchmark runs of calibration_scenes");
  // measured / predicted for each scene, in calibration_scenes' order.
  std::vector<double> ratio;
  double total_cpu_s = 0;
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    total_cpu_s += measured_cpu_s[i];
    ratio.push_back(measured_cpu_s[i] / accuracy::predict(scenes[i].scene, reference).cpu_s);
  }
  const auto machine = accuracy::this_machine();
  v1::CostCalibration c;
  c.set_machine(machine.machine);
  c.set_cpu_model(machine.cpu_model);
  c.set_measured_unix_s(std::chrono::duration_cast<std::chrono::seconds>(
                            std::chrono::system_clock::now().time_since_epoch())
                            .count());
  // Each effect's factor is its run's ratio over the run it adds to (viscous adds to capillary).
  c.set_cpu_s_per_particle_step(reference.cpu_s_per_particle_step() * ratio[0]);
  c.set_capillary_cost_factor(reference.capillary_cost_factor() * ratio[1] / ratio[0]);
  c.set_viscous_bridge_cost_factor(reference.viscous_bridge_cost_factor() * ratio[2] / ratio[1]);
  c.set_rolling_resistance_cost_factor(reference.rolling_resistance_cost_factor() * ratio[3] /
                                       ratio[0]);
  c.set_benchmark_cpu_s(total_cpu_s);
  return c;
}

v1::CostCalibration measure_cost_calibration(const v1::CostAndErrorModel& reference,
                                             const CalibrationProgress& on_run,
                                             const std::function<bool()>& stop_requested) {
  const auto scenes = calibration_scenes();
  std::vector<double> measured;
  for (const auto& [label, scene] : scenes) {
    measured.push_back(measured_cpu_s(scene, stop_requested));
    if (on_run) on_run(label, measured.back());
  }
  return calibration_from_measurements(reference, scenes, measured);
}

}  // namespace meniscus::runner
