// `meniscus campaign submit FILE [--dry-run] [--json] [--model FILE] [--priority N] [--api EP]`:
// expands a campaign's grid here (only this machine can read the campaign's sample file) and
// prints the number of jobs and the quoted CPU time per cell and in total. --dry-run stops there
// (priced with the shipped model or --model, its CPU costs from this machine's cached
// calibration); otherwise meniscusd prices every cell again with its own model and calibration,
// reuses stored results, queues the rest cheapest first, and the campaign id is the last line.
#include <iostream>
#include <memory>
#include <string>

#include "campaign_queries.hpp"
#include "campaign_view.hpp"
#include "client_common.hpp"
#include "meniscus/accuracy/calibration_cache.hpp"
#include "meniscus/accuracy/model.hpp"
#include "meniscus/campaign/campaign_file.hpp"
#include "meniscus/campaign/campaign_quote.hpp"
#include "meniscus/campaign/grid.hpp"
#include "meniscus/common/atomic_file.hpp"
#include "subcommands.hpp"

namespace meniscus::cli {
namespace {

struct CampaignSubmitArgs {
  ApiOptions api;
  std::string file;
  bool dry_run = false;
  bool json = false;
  std::string model;
  int priority = 0;
};

int quote_here(const CampaignSubmitArgs& args, const campaign::LoadedCampaign& loaded,
               const std::vector<campaign::Cell>& cells) {
  const v1::CostAndErrorModel model =
      args.model.empty() ? accuracy::default_model() : accuracy::load_model(args.model);
  const auto cached = accuracy::load_this_machines_calibration();
  if (!cached.note.empty()) std::cerr << "meniscus campaign submit: " << cached.note << "\n";
  const accuracy::PricingModel priced = accuracy::pricing_model(model, cached);
  std::cerr << "meniscus campaign submit: priced with " << priced.calibration << "\n";
  const v1::CampaignQuote quote =
      campaign::quote_campaign(loaded.base.name(), campaign::price_cells(cells, priced.model));
  if (args.json)
    std::cout << quote_json(quote) << "\n";
  else
    print_quote_table(quote);
  return 0;
}

int submit_to_daemon(const CampaignSubmitArgs& args, const campaign::LoadedCampaign& loaded,
                     const std::vector<campaign::Cell>& cells) {
  v1::SubmitCampaign submit;
  submit.set_name(loaded.base.name());
  submit.set_campaign_json(read_whole_file(args.file).value_or(""));
  submit.set_priority(args.priority);
  for (const campaign::Cell& cell : cells) {
    v1::CampaignCellScene& out = *submit.add_cells();
    *out.mutable_grid() = cell.grid;
    *out.mutable_scene() = cell.scene;
  }
  bus::Client client = make_client(args.api);
  const v1::SubmitCampaignReply reply = client.submit_campaign(std::move(submit));
  if (args.json) {
    std::cout << quote_json(reply.quote()) << "\n";
  } else {
    print_quote_table(reply.quote());
    std::cout << "priced by meniscusd with "
              << (reply.campaign().calibration().empty() ? "its shipped coefficients"
                                                         : reply.campaign().calibration())
              << "\n"
              << status_line(reply.campaign()) << "\n";
  }
  std::cout << reply.campaign().id() << std::endl;
  return 0;
}

int submit_campaign(const CampaignSubmitArgs& args) {
  const campaign::LoadedCampaign loaded = campaign::load_campaign(args.file);
  const auto cells = campaign::expand_grid(loaded.campaign, loaded.base);
  if (args.dry_run) return quote_here(args, loaded, cells);
  return submit_to_daemon(args, loaded, cells);
}

void add_submit(CLI::App& group, Context& context) {
  const auto args = std::make_shared<CampaignSubmitArgs>();
  CLI::App* submit = group.add_subcommand(
      "submit",
      "expand a campaign file's grid, print the number of jobs and the quoted CPU time per cell "
      "and in total, then submit it to meniscusd (the campaign id is the last line)");
  submit->add_option("file", args->file, "campaign file (protobuf JSON)")->required();
  submit->add_flag("--dry-run", args->dry_run, "stop after the quote; needs no daemon");
  submit->add_flag("--json", args->json,
                   "the quote as JSON (jobs, predicted_cpu_s, cells, cheapest_first)");
  submit->add_option("--model", args->model,
                     "with --dry-run: a cost and error model (JSON) instead of the shipped one");
  submit->add_option("--priority", args->priority, "priority of the campaign's jobs")
      ->capture_default_str();
  set_daemon_callback(*submit, context, args->api, "campaign submit",
                      [args] { return submit_campaign(*args); });
}

}  // namespace

void register_campaign(CLI::App& app, Context& context) {
  CLI::App* group = app.add_subcommand("campaign", "grids of states around one scene");
  group->require_subcommand(1);
  add_submit(*group, context);
  add_campaign_queries(*group, context);
  add_campaign_report(*group, context);
}

}  // namespace meniscus::cli
