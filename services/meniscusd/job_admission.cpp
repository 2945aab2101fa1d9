#include "job_admission.hpp"

#include <spdlog/spdlog.h>

#include "meniscus/accuracy/choose.hpp"
#include "meniscus/campaign/scene_key.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/scene/derive.hpp"
#include "meniscus/scene/step_limits.hpp"
#include "refusal.hpp"

namespace meniscus::daemon {

AdmittedScene admit_scene(const v1::Scene& scene, const ActiveModel& model,
                          const DaemonConfig& config) {
  AdmittedScene admitted;
  scene::RunPlan plan;
  try {
    if (scene.has_accuracy()) {
      accuracy::Resolved resolved = accuracy::resolve_accuracy(scene, model.model);
      admitted.resolved = std::move(resolved.scene);
      admitted.quote = std::move(resolved.quote);
    } else {
      admitted.resolved = scene;
    }
    plan = scene::plan_run(admitted.resolved, config.threads_per_job);
  } catch (const InputError& e) {
    throw Refusal(v1::Error::INVALID_ARGUMENT, e.what(), e.field());
  }
  if (!scene.has_accuracy()) {
    // A scene with its own knobs runs whether or not the model can price it (an effect the
    // model has no cost for): it is then quoted at zero, and says so in the log.
    try {
      admitted.quote = accuracy::quote_scene(scene, model.model);
    } catch (const InputError& e) {
      spdlog::warn("scene '{}' has no quote: {}", scene.name(), e.what());
    }
  }
  admitted.particles = plan.engine.grains.count;
  if (admitted.particles > config.max_particles) {
    throw Refusal(v1::Error::LIMIT_EXCEEDED,
                  "grains.count = " + std::to_string(admitted.particles) +
                      " is over the limit max_particles = " + std::to_string(config.max_particles),
                  "max_particles");
  }
  if (const auto excess = scene::step_limit_excess(plan, config.max_steps))
    throw Refusal(v1::Error::LIMIT_EXCEEDED, *excess, "max_steps");
  admitted.target_strain = plan.strain;
  admitted.scene_key = campaign::scene_key(admitted.resolved);
  return admitted;
}

}  // namespace meniscus::daemon
