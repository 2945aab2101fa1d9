// `meniscus model push FILE [--name N] [--fitted-on SCENE]...`: stores a cost and error model
// (e.g. the model.json of `meniscus study accuracy`) in meniscusd, which then resolves
// accuracy-targeted scenes with it; prints the model's id.
// `meniscus model list [--json]`: the stored models, newest (active) first.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>

#include "client_common.hpp"
#include "meniscus/accuracy/model.hpp"
#include "meniscus/proto/json.hpp"
#include "model_push.hpp"
#include "subcommands.hpp"

namespace meniscus::cli {
namespace {

struct PushArgs {
  ApiOptions api;
  std::string file;
  std::string name;
  std::vector<std::string> fitted_on;
};

struct ListArgs {
  ApiOptions api;
  std::uint32_t limit = 100;
  bool json = false;
};

int push(const PushArgs& args) {
  ModelToPush model;
  model.model = accuracy::load_model(args.file);  // a bad file stops here, file and field named
  model.name = args.name.empty() ? args.file : args.name;
  model.origin = std::filesystem::absolute(args.file).lexically_normal().string();
  model.fitted_on = args.fitted_on;
  bus::Client client = make_client(args.api);
  const v1::PutAccuracyModelReply reply = push_model(client, model);
  std::cout << reply.model().id() << std::endl;
  std::cerr << pushed_text(reply) << "\n";
  return 0;
}

int list(const ListArgs& args) {
  v1::Request request;
  request.mutable_list_accuracy_models()->set_limit(args.limit);
  const v1::Reply reply = call_daemon(args.api, std::move(request));
  const v1::ListAccuracyModelsReply& models = reply.list_accuracy_models();
  if (args.json) {
    std::cout << proto::to_json(models, {.indented = true});
    return 0;
  }
  if (models.models().empty()) {
    std::cout << "no stored model: accuracy-targeted scenes are resolved with the shipped default "
                 "(docs/accuracy.md)\n";
    return 0;
  }
  std::cout << fmt::format("{:>4}  {:<6}  {:<19}  {:>10}  {:>7}  {:<24}  {}\n", "ID", "ACTIVE",
                           "CREATED", "CPU_S/P-S", "MU_STAT", "NAME", "ORIGIN");
  for (const v1::StoredAccuracyModel& m : models.models()) {
    std::cout << fmt::format("{:>4}  {:<6}  {:<19}  {:>10.3g}  {:>7.3g}  {:<24}  {}\n", m.id(),
                             m.active() ? "yes" : "", local_time(m.created_unix_ms()),
                             m.model().cpu_s_per_particle_step(), m.model().mu_eff().statistics(),
                             m.name(), m.origin());
  }
  return 0;
}

}  // namespace

void register_model(CLI::App& app, Context& context) {
  CLI::App* group = app.add_subcommand(
      "model", "the cost and error models meniscusd resolves accuracy-targeted scenes with");
  group->require_subcommand(1);

  auto push_args = std::make_shared<PushArgs>();
  CLI::App* push_cmd = group->add_subcommand(
      "push", "store a model (JSON, e.g. a study's model.json) in meniscusd; prints its id");
  push_cmd->add_option("file", push_args->file, "the model (protobuf JSON)")->required();
  push_cmd->add_option("--name", push_args->name, "a name to list it by (default: the path)");
  push_cmd->add_option("--fitted-on", push_args->fitted_on,
                       "a scene the model was fitted on (repeatable)");
  set_daemon_callback(*push_cmd, context, push_args->api, "model push",
                      [push_args] { return push(*push_args); });

  auto list_args = std::make_shared<ListArgs>();
  CLI::App* list_cmd =
      group->add_subcommand("list", "the models stored in meniscusd, newest (active) first");
  list_cmd->add_option("--limit", list_args->limit, "at most this many")->capture_default_str();
  list_cmd->add_flag("--json", list_args->json,
                     "the reply as protobuf JSON (models and the shipped default)");
  set_daemon_callback(*list_cmd, context, list_args->api, "model list",
                      [list_args] { return list(*list_args); });
}

}  // namespace meniscus::cli
