#include "job_pricing.hpp"

#include "meniscus/accuracy/calibration.hpp"
#include "meniscus/accuracy/choose.hpp"
#include "meniscus/accuracy/model.hpp"
#include "meniscus/scene/derive.hpp"
#include "meniscus/storage/accuracy_model_store.hpp"
#include "meniscus/storage/calibration_store.hpp"

namespace meniscus::daemon {

v1::CostAndErrorModel submitted_model(storage::Database& db, const v1::Job& job) {
  v1::CostAndErrorModel model = accuracy::default_model();
  if (job.accuracy_model_id() != 0) {
    auto stored = storage::AccuracyModelStore(db).find(job.accuracy_model_id());
    if (!stored) throw JobModelMissing("its " + job.accuracy_model() + " is not stored");
    model = std::move(*stored->mutable_model());
  }
  if (const auto calibration = storage::CalibrationStore(db).of_job(job.id()))
    return accuracy::calibrated(model, *calibration);
  return model;
}

v1::Scene concrete_scene(const v1::Scene& scene, const v1::CostAndErrorModel& submitted) {
  return scene.has_accuracy() ? accuracy::resolve_accuracy(scene, submitted).scene : scene;
}

double predicted_job_cpu_s(const v1::Scene& scene, const v1::CostAndErrorModel& submitted,
                           const std::optional<v1::CostCalibration>& current) {
  const v1::Scene concrete = concrete_scene(scene, submitted);
  return accuracy::predict(concrete,
                           current ? accuracy::calibrated(submitted, *current) : submitted)
      .cpu_s;
}

void refine_with_job(v1::CostCalibration& calibration, const v1::Scene& scene,
                     const v1::CostAndErrorModel& submitted, const v1::Summary& summary) {
  const scene::RunPlan plan = scene::plan_run(concrete_scene(scene, submitted), 1);
  const double predicted_cpu_s =
      accuracy::predict_plan(plan, summary.particles(), summary.strain(),
                             accuracy::calibrated(submitted, calibration))
          .cpu_s;
  const auto& effects = plan.engine.effects;
  accuracy::fold_in_job(calibration,
                        {.capillary = effects.has<dem::Capillary>(),
                         .viscous_bridge = effects.has<dem::ViscousBridge>(),
                         .rolling_resistance = effects.has<dem::RollingResistance>()},
                        summary.cpu_s(), predicted_cpu_s);
}

}  // namespace meniscus::daemon
