// `meniscus cancel JOB`: stop a queued or running job; waits (a few seconds at most) until the
// daemon has marked it cancelled. Exit 0 when it ends cancelled, 1 otherwise.
#include <chrono>
#include <iostream>
#include <memory>
#include <thread>

#include "client_common.hpp"
#include "subcommands.hpp"

namespace meniscus::cli {
namespace {

struct CancelArgs {
  ApiOptions api;
  std::uint64_t job_id = 0;
  double wait_s = 5;
};

int cancel(const CancelArgs& args) {
  bus::Client client = make_client(args.api);
  v1::Job job = client.cancel_job(args.job_id);
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(args.wait_s);
  while (job.state() == v1::JOB_STATE_RUNNING && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    job = client.get_job(args.job_id);
  }
  if (job.state() == v1::JOB_STATE_CANCELLED) {
    std::cout << "job " << job.id() << " cancelled" << std::endl;
    return 0;
  }
  std::cerr << "meniscus cancel: job " << job.id() << " is " << bus::job_state_name(job.state())
            << (job.state() == v1::JOB_STATE_RUNNING ? " (the cancel is on its way)" : "") << "\n";
  return 1;
}

}  // namespace

void register_cancel(CLI::App& app, Context& context) {
  auto args = std::make_shared<CancelArgs>();
  CLI::App* cmd = app.add_subcommand("cancel", "cancel a queued or running job");
  cmd->add_option("job", args->job_id, "job id")->required();
  cmd->add_option("--wait", args->wait_s, "seconds to wait for a running job to stop")
      ->capture_default_str();
  set_daemon_callback(*cmd, context, args->api, "cancel", [args] { return cancel(*args); });
}

}  // namespace meniscus::cli
