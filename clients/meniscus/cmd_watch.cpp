// `meniscus watch JOB`: a progress bar until the job ends (exit 0 when done, 1 otherwise).
#include <memory>

#include "client_common.hpp"
#include "client_watch.hpp"
#include "subcommands.hpp"

namespace meniscus::cli {
namespace {

struct WatchArgs {
  ApiOptions api;
  std::uint64_t job_id = 0;
};

}  // namespace

void register_watch(CLI::App& app, Context& context) {
  auto args = std::make_shared<WatchArgs>();
  CLI::App* cmd = app.add_subcommand("watch", "follow a job of meniscusd until it ends");
  cmd->add_option("job", args->job_id, "job id")->required();
  add_api_options(*cmd, args->api, /*with_events=*/true);
  cmd->callback([args, &context] {
    context.exit_code = run_client_command("watch", [&] {
      bus::Client client = make_client(args->api);
      return watch_job(client, args->api, args->job_id);
    });
  });
}

}  // namespace meniscus::cli
