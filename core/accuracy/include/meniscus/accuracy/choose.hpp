#pragma once
// Accuracy-targeted scenes: the cheapest configuration (N, strain, f, kappa) predicted to meet
// `accuracy.mu_eff_abs` and/or `accuracy.solid_fraction_abs`. Knobs the scene gives stay fixed.
// The candidates form a fixed grid and the cheapest feasible one wins, so a tighter target never
// gets a cheaper configuration (the feasible set only shrinks).
#include "meniscus/v1/accuracy.pb.h"
#include "meniscus/v1/scene.pb.h"

namespace meniscus::accuracy {

struct Resolved {
  v1::Scene scene;  // the concrete scene: knobs set, accuracy block removed
  v1::Quote quote;
};

// Throws InputError (field "accuracy...") when no candidate is predicted to meet the target, with
// the best one's predicted error and cost in the message.
Resolved resolve_accuracy(const v1::Scene& scene, const v1::CostAndErrorModel& model);

// The quote of any scene: the chosen configuration for an accuracy scene, or the prediction for
// a scene with its knobs given.
v1::Quote quote_scene(const v1::Scene& scene, const v1::CostAndErrorModel& model);

// The scene with a configuration's knobs written in.
v1::Scene with_configuration(const v1::Scene& scene, const v1::Configuration& configuration);

}  // namespace meniscus::accuracy
