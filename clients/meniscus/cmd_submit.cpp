// `meniscus submit SCENE.json [--watch] [--name N] [--priority P] [--tag T]...`: queue a scene on
// meniscusd. Without --watch only the job id is printed on stdout, for scripts.
// `--quote [--json]` prints the configuration and predicted cost instead, without a daemon (the
// shipped model or --model FILE, its CPU costs from this machine's cached calibration when there
// is one); with --daemon-model meniscusd quotes with its active model.
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include "meniscus/accuracy/calibration_cache.hpp"
#include "meniscus/accuracy/choose.hpp"
#include "meniscus/accuracy/model.hpp"

#include "client_common.hpp"
#include "client_watch.hpp"
#include "meniscus/scene/scene_io.hpp"
#include "subcommands.hpp"

namespace meniscus::cli {
namespace {

struct SubmitArgs {
  ApiOptions api;
  std::string scene;
  std::string name;
  int priority = 0;
  std::vector<std::string> tags;
  bool watch = false;
  bool quote = false;
  bool json = false;
  std::string model;
  bool daemon_model = false;
};

std::string duration_text(double seconds) {
  char text[64];
  if (seconds < 120)
    std::snprintf(text, sizeof text, "%.3g s", seconds);
  else if (seconds < 7200)
    std::snprintf(text, sizeof text, "%.3g min", seconds / 60);
  else
    std::snprintf(text, sizeof text, "%.3g h", seconds / 3600);
  return text;
}

std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

struct ModelQuote {
  v1::Quote quote;
  std::string model;  // which model priced it
};

// Priced for this machine: a benchmark of seconds has no place inside a quote, so without a cached
// calibration the shipped coefficients price it and the user is told how to calibrate.
ModelQuote quote_locally(const SubmitArgs& args, const v1::Scene& scene) {
  const v1::CostAndErrorModel model =
      args.model.empty() ? accuracy::default_model() : accuracy::load_model(args.model);
  const auto cached = accuracy::load_this_machines_calibration();
  if (!cached.note.empty()) std::cerr << "meniscus submit --quote: " << cached.note << "\n";
  const accuracy::PricingModel priced = accuracy::pricing_model(model, cached);
  v1::Quote quote = accuracy::quote_scene(scene, priced.model);
  quote.set_calibration(priced.calibration);
  return {std::move(quote), args.model};
}

ModelQuote quote_on_daemon(const SubmitArgs& args, const v1::Scene& scene) {
  v1::Request request;
  *request.mutable_quote_scene()->mutable_scene() = scene;
  const v1::Reply reply = call_daemon(args.api, std::move(request));
  return {reply.quote_scene().quote(), "meniscusd's " + reply.quote_scene().accuracy_model()};
}

int quote(const SubmitArgs& args) {
  const v1::Scene scene = scene::load_scene_file(args.scene);
  const auto [q, model] =
      args.daemon_model ? quote_on_daemon(args, scene) : quote_locally(args, scene);
  if (args.json) {
    std::cout << accuracy::quote_to_json(q);
    return 0;
  }
  std::cout << "configuration: N = " << q.particles() << ", strain " << q.strain()
            << ", timestep fraction " << q.timestep_fraction() << ", "
            << (q.has_stiffness_level() ? "stiffness level " + number_text(q.stiffness_level())
                                        : std::string("real stiffness"))
            << " (kappa " << q.kappa() << ")\n";
  std::cout << "predicted: " << duration_text(q.predicted_cpu_s()) << " of CPU (" << q.steps()
            << " sheared steps), mu_eff +- " << q.predicted_mu_eff_err() << ", phi +- "
            << q.predicted_solid_fraction_err() << "\n";
  if (q.has_target_mu_eff_abs() || q.has_target_solid_fraction_abs()) {
    std::cout << "target:";
    if (q.has_target_mu_eff_abs()) std::cout << " mu_eff +- " << q.target_mu_eff_abs();
    if (q.has_target_solid_fraction_abs()) std::cout << " phi +- " << q.target_solid_fraction_abs();
    std::cout << " (cheapest of " << q.candidates() << " configurations)\n";
  }
  std::cout << "model: " << (model.empty() ? "shipped default" : model) << "\n";
  if (!q.calibration().empty()) std::cout << "calibration: " << q.calibration() << "\n";
  return 0;
}

int submit(const SubmitArgs& args) {
  if (args.quote) return quote(args);
  v1::SubmitJob request;
  *request.mutable_scene() = scene::load_scene_file(args.scene);  // bad scenes stop here
  request.set_name(args.name);
  request.set_priority(args.priority);
  for (const auto& tag : args.tags) request.add_tags(tag);

  bus::Client client = make_client(args.api);
  const v1::SubmitJobReply reply = client.submit_job(request);
  const std::uint64_t job_id = reply.job().id();
  if (!args.watch) {
    std::cout << job_id << std::endl;
    return 0;
  }
  std::cerr << "job " << job_id << " submitted\n";
  return watch_job(client, args.api, job_id);
}

}  // namespace

void register_submit(CLI::App& app, Context& context) {
  auto args = std::make_shared<SubmitArgs>();
  CLI::App* cmd = app.add_subcommand("submit", "queue a scene on meniscusd; prints the job id");
  cmd->add_option("scene", args->scene, "scene file (protobuf JSON)")->required();
  cmd->add_flag("--watch", args->watch, "follow the job until it ends");
  auto* quote_flag = cmd->add_flag(
      "--quote", args->quote,
      "print the configuration and its predicted CPU time and errors; submits nothing "
      "and needs no daemon (unless --daemon-model)");
  cmd->add_flag("--json", args->json, "with --quote: the quote as JSON");
  auto* model =
      cmd->add_option("--model", args->model,
                      "with --quote: a cost and error model (JSON) instead of the shipped one");
  cmd->add_flag("--daemon-model", args->daemon_model,
                "with --quote: ask meniscusd (--api) to quote with the model its submits use (the "
                "newest pushed with `meniscus model push`, else the shipped one)")
      ->excludes(model)
      ->needs(quote_flag);
  cmd->add_option("--name", args->name, "job name (default: the scene's name)");
  cmd->add_option("--priority", args->priority, "higher runs first")->capture_default_str();
  cmd->add_option("--tag", args->tags, "a tag to find the job by (repeatable)");
  set_daemon_callback(
      *cmd, context, args->api, "submit", [args] { return submit(*args); }, /*with_events=*/true);
}

}  // namespace meniscus::cli
