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
  set_daemon_callback(
      *cmd, context, args->api, "watch",
      [args] {
        bus::Client client = make_client(args->api);
        return watch_job(client, args->api, args->job_id);
      },
      /*with_events=*/true);
}

}  // namespace meniscus::cli
