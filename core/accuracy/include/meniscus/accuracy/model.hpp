#pragma once
// The cost and error model of a sheared run (proto meniscus.v1.CostAndErrorModel): what a
// configuration will cost in CPU seconds and how far its mu_eff and phi may be from the truth.
// Cost: seconds per particle-step x N x (preparation + sheared steps), the steps from the scene
// planner (dt ~ f sqrt(m / k), steps per strain ~ sqrt(kappa) / (I f), physics.md section 5).
// Error: the terms in quadrature documented in accuracy.proto.
#include <optional>
#include <string>

#include "meniscus/scene/derive.hpp"
#include "meniscus/v1/accuracy.pb.h"
#include "meniscus/v1/scene.pb.h"

namespace meniscus::accuracy {

// The shipped coefficients (docs/accuracy.md says where they come from).
v1::CostAndErrorModel default_model();

// The first coefficient a usable model cannot have (non-finite, negative, a zero cost, a margin
// outside (0, 1]): its field path ("mu_eff.statistics") and what is wrong; nullopt when usable.
struct ModelProblem {
  std::string field;
  std::string message;
};
std::optional<ModelProblem> check_model(const v1::CostAndErrorModel& model);

// Reads a model from protobuf JSON (unknown fields refused, then check_model); throws InputError
// naming the file and the field.
v1::CostAndErrorModel load_model(const std::string& path);
v1::CostAndErrorModel model_from_json(const std::string& json, const std::string& origin);
std::string model_to_json(const v1::CostAndErrorModel& model);
// A quote as JSON; `stiffness_level` is null for the real stiffness.
std::string quote_to_json(const v1::Quote& quote);

struct Prediction {
  double cpu_s = 0;
  double mu_eff_err = 0;
  double solid_fraction_err = 0;
  double kappa = 0;
  double shear_steps = 0;
  double preparation_steps = 0;
};

// For a scene whose knobs are all given (no accuracy block); throws InputError like plan_run.
Prediction predict(const v1::Scene& scene, const v1::CostAndErrorModel& model);

// The same from a plan, for N grains sheared to `strain` (the plan's own N and strain ignored):
// the timestep and kappa do not depend on either, so a grid needs one plan per (f, kappa).
// The product of the cost factors of the enabled effects: the model's <name>_cost_factor of each
// effect of the list (meniscus/dem/effects.hpp), in list order.
double effects_cost_factor(const dem::EffectParams& effects, const v1::CostAndErrorModel& model);

Prediction predict_plan(const scene::RunPlan& plan, double n, double strain,
                        const v1::CostAndErrorModel& model);

// The strain over which a run of `strain` averages (the transient dropped, at least half kept).
double averaging_window(double strain, const v1::CostAndErrorModel& model);

// mu_eff expected before the run, to scale its statistical error: mu_MC + C*/P*-like growth with
// cohesion (the fluctuations of mu_eff are roughly proportional to mu_eff itself).
double prior_mu_eff(const v1::Scene& scene);

}  // namespace meniscus::accuracy
