// `meniscus priority JOB N`: moves a queued job in the queue (higher runs first). Only its owner
// or an admin may.
#include <iostream>
#include <memory>

#include "client_common.hpp"
#include "subcommands.hpp"

namespace meniscus::cli {
namespace {

struct PriorityArgs {
  ApiOptions api;
  std::uint64_t job_id = 0;
  int priority = 0;
};

int set_priority(const PriorityArgs& args) {
  v1::Request request;
  request.mutable_set_job_priority()->set_job_id(args.job_id);
  request.mutable_set_job_priority()->set_priority(args.priority);
  const v1::Job job = call_daemon(args.api, std::move(request)).set_job_priority().job();
  std::cout << "job " << job.id() << " priority " << job.priority() << std::endl;
  return 0;
}

}  // namespace

void register_priority(CLI::App& app, Context& context) {
  auto args = std::make_shared<PriorityArgs>();
  CLI::App* cmd = app.add_subcommand("priority", "change a queued job's priority");
  cmd->add_option("job", args->job_id, "job id")->required();
  cmd->add_option("priority", args->priority, "the new priority (higher runs first)")->required();
  set_daemon_callback(*cmd, context, args->api, "priority", [args] { return set_priority(*args); });
}

}  // namespace meniscus::cli
