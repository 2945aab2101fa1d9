#include "campaign_queries.hpp"

#include <chrono>
#include <iostream>
#include <memory>
#include <thread>

#include "campaign_view.hpp"
#include "client_common.hpp"

namespace meniscus::cli {
namespace {

struct StatusArgs {
  ApiOptions api;
  std::uint64_t campaign_id = 0;
  bool json = false;
  bool wait = false;
  double poll_s = 2;
};

bool ended(const v1::CampaignStatus& status) {
  return status.queued() == 0 && status.running() == 0;
}

// Exit 0 when every cell is done (or, without --wait, whatever the state); 1 when it ended with
// failed or cancelled cells.
int status(const StatusArgs& args) {
  bus::Client client = make_client(args.api);
  v1::CampaignStatus current = client.get_campaign(args.campaign_id);
  if (args.wait) {
    std::string last_line;
    while (!ended(current)) {
      const std::string line = status_line(current);
      if (line != last_line) std::cerr << line << std::endl;
      last_line = line;
      std::this_thread::sleep_for(std::chrono::duration<double>(args.poll_s));
      current = client.get_campaign(args.campaign_id);
    }
  }
  if (args.json)
    std::cout << status_json(current) << "\n";
  else
    print_status_table(current);
  if (args.wait && current.done() != current.cells_total()) return 1;
  return 0;
}

struct ListArgs {
  ApiOptions api;
  std::uint32_t limit = 0;
};

int list(const ListArgs& args) {
  bus::Client client = make_client(args.api);
  for (const auto& campaign : client.list_campaigns(args.limit))
    std::cout << status_line(campaign) << "\n";
  return 0;
}

struct CancelArgs {
  ApiOptions api;
  std::uint64_t campaign_id = 0;
};

int cancel(const CancelArgs& args) {
  bus::Client client = make_client(args.api);
  const v1::CampaignStatus status = client.cancel_campaign(args.campaign_id);
  std::cout << status_line(status) << "\n";
  return 0;
}

}  // namespace

void add_campaign_queries(CLI::App& group, Context& context) {
  const auto status_args = std::make_shared<StatusArgs>();
  CLI::App* status_cmd = group.add_subcommand(
      "status", "the grid with each cell's state, mu_eff and phi where done, progress and ETA");
  status_cmd->add_option("campaign", status_args->campaign_id, "campaign id")->required();
  status_cmd->add_flag("--json", status_args->json,
                       "as JSON: the campaign's counts and its cells (state, grid values, job, "
                       "mu_eff, solid_fraction)");
  status_cmd->add_flag("--wait", status_args->wait,
                       "wait until no cell is queued or running, printing progress on stderr; "
                       "exit 1 unless every cell is done");
  status_cmd->add_option("--poll", status_args->poll_s, "seconds between two polls with --wait")
      ->capture_default_str();
  set_daemon_callback(*status_cmd, context, status_args->api, "campaign status",
                      [status_args] { return status(*status_args); });

  const auto list_args = std::make_shared<ListArgs>();
  CLI::App* list_cmd = group.add_subcommand("list", "campaigns, newest first, one line each");
  list_cmd->add_option("--limit", list_args->limit, "at most this many (0: the daemon's default)");
  set_daemon_callback(*list_cmd, context, list_args->api, "campaign list",
                      [list_args] { return list(*list_args); });

  const auto cancel_args = std::make_shared<CancelArgs>();
  CLI::App* cancel_cmd = group.add_subcommand(
      "cancel",
      "cancel the queued and running jobs a campaign created (not the results it reused)");
  cancel_cmd->add_option("campaign", cancel_args->campaign_id, "campaign id")->required();
  set_daemon_callback(*cancel_cmd, context, cancel_args->api, "campaign cancel",
                      [cancel_args] { return cancel(*cancel_args); });
}

}  // namespace meniscus::cli
