// `meniscus submit SCENE.json [--watch] [--name N] [--priority P] [--tag T]...`: queue a scene on
// meniscusd. Without --watch only the job id is printed on stdout, for scripts.
#include <iostream>
#include <memory>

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
};

int submit(const SubmitArgs& args) {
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
  cmd->add_option("--name", args->name, "job name (default: the scene's name)");
  cmd->add_option("--priority", args->priority, "higher runs first")->capture_default_str();
  cmd->add_option("--tag", args->tags, "a tag to find the job by (repeatable)");
  add_api_options(*cmd, args->api, /*with_events=*/true);
  cmd->callback([args, &context] {
    context.exit_code = run_client_command("submit", [&] { return submit(*args); });
  });
}

}  // namespace meniscus::cli
