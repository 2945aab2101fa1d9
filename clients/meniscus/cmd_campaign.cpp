// `meniscus campaign submit FILE --dry-run [--json] [--model FILE]`: expands a campaign's grid,
// prices every cell (core/accuracy, the shipped model or --model) and prints the number of jobs,
// the quoted CPU time per cell and the total, without a daemon. Submitting to meniscusd needs the
// daemon's campaign support, which this build does not have yet.
#include <cstdio>
#include <iostream>
#include <memory>
#include <set>
#include <string>

#include "client_common.hpp"
#include "meniscus/accuracy/model.hpp"
#include "meniscus/campaign/campaign_file.hpp"
#include "meniscus/campaign/campaign_quote.hpp"
#include "meniscus/campaign/grid.hpp"
#include "meniscus/experiment/lab_files.hpp"
#include "subcommands.hpp"

namespace meniscus::cli {
namespace {

struct CampaignSubmitArgs {
  ApiOptions api;
  std::string file;
  bool dry_run = false;
  bool json = false;
  std::string model;
};

std::string value_cell(const google::protobuf::Struct& grid, const std::string& axis) {
  const auto it = grid.fields().find(axis);
  if (it == grid.fields().end()) return "-";
  if (it->second.kind_case() == google::protobuf::Value::kStringValue)
    return it->second.string_value();
  char text[32];
  std::snprintf(text, sizeof text, "%g", it->second.number_value());
  return text;
}

std::string hours_text(double seconds) {
  char text[64];
  std::snprintf(text, sizeof text, "%.4g CPU s (%.3g CPU h)", seconds, seconds / 3600);
  return text;
}

// The axes of the file, in the order the grid varies them.
std::vector<std::string> axes_of(const v1::CampaignQuote& quote) {
  std::vector<std::string> named = {"reduced_pressure", "liquid_content", "inertial_number"};
  std::set<std::string> others;
  for (const auto& cell : quote.cells())
    for (const auto& [axis, value] : cell.grid().fields())
      if (axis != named[0] && axis != named[1] && axis != named[2]) others.insert(axis);
  std::vector<std::string> axes;
  for (const auto& axis : named)
    for (const auto& cell : quote.cells())
      if (cell.grid().fields().count(axis) > 0) {
        axes.push_back(axis);
        break;
      }
  axes.insert(axes.end(), others.begin(), others.end());
  return axes;
}

void print_table(const v1::CampaignQuote& quote) {
  const std::vector<std::string> axes = axes_of(quote);
  std::printf("%5s", "cell");
  for (const auto& axis : axes) std::printf("  %16s", axis.c_str());
  std::printf("  %9s  %7s  %15s\n", "particles", "strain", "predicted_cpu_s");
  for (const auto& cell : quote.cells()) {
    std::printf("%5u", cell.index());
    for (const auto& axis : axes) std::printf("  %16s", value_cell(cell.grid(), axis).c_str());
    std::printf("  %9u  %7.3g  %15.4g", cell.quote().particles(), cell.quote().strain(),
                cell.predicted_cpu_s());
    if (cell.has_same_as()) std::printf("  (same scene as cell %u: no job)", cell.same_as());
    std::printf("\n");
  }
  std::printf("campaign %s: %zu cells, %u jobs, predicted %s\n", quote.name().c_str(),
              static_cast<std::size_t>(quote.cells_size()), quote.jobs(),
              hours_text(quote.predicted_cpu_s()).c_str());
}

int submit_campaign(const CampaignSubmitArgs& args) {
  const campaign::LoadedCampaign loaded = campaign::load_campaign(args.file);
  const auto cells = campaign::expand_grid(loaded.campaign, loaded.base);
  const v1::CostAndErrorModel model =
      args.model.empty() ? accuracy::default_model() : accuracy::load_model(args.model);
  const v1::CampaignQuote quote =
      campaign::quote_campaign(loaded.base.name(), campaign::price_cells(cells, model));
  if (args.json)
    std::cout << experiment::to_json(quote) << "\n";
  else
    print_table(quote);
  if (args.dry_run) return 0;
  std::cerr << "meniscus campaign submit: submitting needs meniscusd's campaign support, which "
               "this build does not have yet; use --dry-run for the quote\n";
  return 1;
}

void add_submit_options(CLI::App& submit, CampaignSubmitArgs& args) {
  submit.add_option("file", args.file, "campaign file (protobuf JSON)")->required();
  submit.add_flag("--dry-run", args.dry_run, "stop after the quote; needs no daemon");
  submit.add_flag("--json", args.json,
                  "the quote as JSON (jobs, predicted_cpu_s, cells, cheapest_first)");
  submit.add_option("--model", args.model,
                    "a cost and error model (JSON) instead of the shipped one");
  add_api_options(submit, args.api);
}

}  // namespace

void register_campaign(CLI::App& app, Context& context) {
  CLI::App* group = app.add_subcommand("campaign", "grids of states around one scene");
  group->require_subcommand(1);
  const auto submit_args = std::make_shared<CampaignSubmitArgs>();
  CLI::App* submit = group->add_subcommand(
      "submit",
      "expand a campaign file's grid, print the number of jobs and the quoted CPU time per cell "
      "and in total, then submit it to meniscusd");
  add_submit_options(*submit, *submit_args);
  submit->callback([submit_args, &context] {
    context.exit_code =
        run_client_command("campaign submit", [&] { return submit_campaign(*submit_args); });
  });
  add_campaign_report(*group, context);
}

}  // namespace meniscus::cli
