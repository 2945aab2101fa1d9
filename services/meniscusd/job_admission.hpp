#pragma once
// What a scene must pass to become a job, whether it comes alone (SubmitJob) or as a campaign's
// cell: its accuracy target resolved with the model fixed now (so that the worker, and a resume,
// runs the configuration checked here), the run planned, the particle and step limits applied,
// its quote and its reuse key.
#include <cstdint>
#include <string>

#include "accuracy_models.hpp"
#include "daemon_config.hpp"
#include "meniscus/v1/accuracy.pb.h"
#include "meniscus/v1/scene.pb.h"

namespace meniscus::daemon {

struct AdmittedScene {
  v1::Scene resolved;  // the scene that will run: accuracy target resolved into knobs
  v1::Quote quote;     // priced with the model
  std::string scene_key;
  std::uint32_t particles = 0;
  double target_strain = 0;
};

// Throws Refusal: INVALID_ARGUMENT (the scene's field) for a scene that cannot run or a
// target no configuration meets, LIMIT_EXCEEDED (max_particles, max_steps) over a limit.
AdmittedScene admit_scene(const v1::Scene& scene, const ActiveModel& model,
                          const DaemonConfig& config);

}  // namespace meniscus::daemon
