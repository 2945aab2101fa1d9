// `meniscus study accuracy --scene S [--vary FIELD=v1,v2,...]... [--reference FIELD=v]...
//  [--out DIR] [--threads N] [--via-daemon] [--store-model [--model-name N]] [--api EP]`: runs each
//  configuration (one knob at a
// time around the scene) locally one after the other, or as meniscusd jobs submitted at once,
// measures its error against a reference and writes DIR/study.csv (also printed as a table),
// DIR/<knob>.png/.svg and DIR/pareto.png/.svg (mu_eff error against CPU time, with the CSV behind
// each), DIR/model.json (the cost and error model fitted from the rows) and each run's files in
// DIR/runs/<label>/. A run already there with status ok and the same scene is reused, so an
// interrupted study resumes. --store-model pushes the fitted model into meniscusd (--api) once
// every configuration has finished.
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>

#include "client_common.hpp"
#include "meniscus/accuracy/model.hpp"
#include "meniscus/accuracy/study.hpp"
#include "meniscus/common/atomic_file.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/scene/scene_io.hpp"
#include "model_push.hpp"
#include "study_figures.hpp"
#include "study_model.hpp"
#include "study_runs.hpp"
#include "study_table.hpp"
#include "subcommands.hpp"

namespace meniscus::cli {
namespace {

namespace fs = std::filesystem;
constexpr const char* kName = "meniscus study accuracy";

struct StudyArgs {
  std::string scene;
  std::vector<std::string> vary;
  std::vector<std::string> reference;
  std::string out = "study-out";
  StudyRunOptions run;  // --threads, --via-daemon; its api also serves --store-model
  bool store_model = false;
  std::string model_name;  // with --store-model; default "study <out>"
};

struct StudyInput {
  accuracy::StudyPlan plan;
  std::vector<accuracy::Knob> knobs;  // varied, in the order given
};

StudyInput read_input(const StudyArgs& args) {
  const v1::Scene scene = scene::load_scene_file(args.scene);
  StudyInput input;
  std::vector<accuracy::VarySpec> vary;
  for (const std::string& spec : args.vary) {
    vary.push_back(accuracy::parse_vary(spec));
    input.knobs.push_back(vary.back().knob);
  }
  std::vector<accuracy::KnobSetting> reference;
  for (const std::string& spec : args.reference) reference.push_back(accuracy::parse_setting(spec));
  try {
    input.plan = accuracy::plan_study(scene, vary, reference);
  } catch (const InputError& e) {
    // The planner's complaints are about the scene or a value given for it.
    throw InputError(e.field().rfind("--", 0) == 0 ? "" : args.scene + " with --vary/--reference",
                     e.what());
  }
  return input;
}

int study(const StudyArgs& args) {
  const StudyInput input = read_input(args);
  const fs::path out = args.out;
  // Fail before the runs, not after them, when the model could not be stored.
  if (args.store_model && !args.run.via_daemon) make_client(args.run.api).ping();
  fs::create_directories(out / "runs");
  std::cerr << fmt::format("study: {} configurations; reference: {}\n",
                           input.plan.configurations.size(), input.plan.reference_explanation);

  std::vector<StudyRow> rows = measure_all(input.plan, out, args.run);
  compare_with_reference(rows);
  mark_pareto(rows);

  write_file_atomically(out / "study.csv", study_csv(rows));
  print_table(std::cout, rows);
  const v1::CostAndErrorModel model = fitted_model(rows, args.scene);
  write_file_atomically(out / "model.json", accuracy::model_to_json(model) + "\n");
  try {
    write_study_figures(out, rows, input.knobs);
  } catch (const std::runtime_error& e) {
    std::cerr << kName << ": figures: " << e.what() << "\n";
    return 1;
  }
  std::cerr << fmt::format("study: wrote {} (study.csv, model.json, figures, runs/)\n",
                           out.string());
  const bool all_ok = std::all_of(rows.begin(), rows.end(), [](auto& r) { return r.ok; });
  if (args.store_model) {
    // A fit missing configurations would replace the daemon's model with partial coefficients.
    if (!all_ok) {
      std::cerr << kName
                << ": not every configuration finished: model.json not stored in meniscusd\n";
    } else {
      bus::Client client = make_client(args.run.api);
      ModelToPush push{model,
                       args.model_name.empty() ? "study " + out.string() : args.model_name,
                       fs::absolute(out).lexically_normal().string(),
                       {args.scene}};
      std::cerr << "study: " << pushed_text(push_model(client, push)) << "\n";
    }
  }
  return all_ok ? 0 : 3;
}

}  // namespace

void register_study(CLI::App& app, Context& context) {
  CLI::App* group = app.add_subcommand("study", "studies over many runs");
  group->require_subcommand(1);
  auto args = std::make_shared<StudyArgs>();
  CLI::App* cmd = group->add_subcommand(
      "accuracy",
      "run a scene one knob at a time, measure each configuration's error against a reference "
      "and its CPU time; table, Pareto figures and a fitted cost and error model");
  cmd->add_option("--scene", args->scene, "the base scene (protobuf JSON)")->required();
  cmd->add_option("--vary", args->vary,
                  "FIELD=v1,v2,... (repeatable); FIELD: grains.count, run.strain, "
                  "run.timestep_fraction, material.stiffness_level (values may be `real`)");
  cmd->add_option("--reference", args->reference,
                  "FIELD=value (repeatable): the reference configuration (default: the most "
                  "accurate value of each varied knob)");
  cmd->add_option("--out", args->out, "output folder")->capture_default_str();
  cmd->add_option("--threads", args->run.threads, "threads for each run's force computation")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cmd->add_flag("--via-daemon", args->run.via_daemon,
                "submit the configurations to meniscusd as jobs (all at once) instead of running "
                "them here one after the other");
  auto* store = cmd->add_flag("--store-model", args->store_model,
                              "push the fitted model.json into meniscusd at the end (as `meniscus "
                              "model push`): accuracy-targeted scenes are then resolved with it");
  cmd->add_option("--model-name", args->model_name,
                  "with --store-model: the name to list the model by (default: study <out>)")
      ->needs(store);
  // Bad input exits 2 with one line; an unreachable daemon 1.
  set_daemon_callback(*cmd, context, args->run.api, "study accuracy",
                      [args] { return study(*args); });
}

}  // namespace meniscus::cli
