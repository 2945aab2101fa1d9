// `meniscus campaign report ID --out DIR [--gnuplot PATH] [--min-reduced-pressure P] [--api EP]`:
// the seed paper's Fig. 6a, 6b, 8 and 9 from a campaign's done cells (PNG, SVG and the CSV behind
// each), with the stored experiment steady states of the same material overlaid, and the fitted
// mu_MC and C* per liquid content beside Rumpf's C* (cohesion.csv, and printed).
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "campaign_report_files.hpp"
#include "client_common.hpp"
#include "meniscus/campaign/campaign_report.hpp"
#include "meniscus/campaign/cell_state.hpp"
#include "subcommands.hpp"

namespace meniscus::cli {
namespace {

// The daemon's largest ListSteadyStates page: every stored experiment, in practice.
constexpr std::uint32_t kSteadyStateLimit = 100000;

struct CampaignReportArgs {
  ApiOptions api;
  std::uint64_t campaign_id = 0;
  std::string out;
  std::string gnuplot = "gnuplot";
  double min_reduced_pressure = campaign::CohesionOptions{}.min_reduced_pressure;
};

// The stored experiment steady states; nullopt, and `why_not` says why, when the daemon does not
// answer the query: the campaign's own figures are still written.
std::optional<std::vector<v1::SteadyStateRecord>> stored_experiments(bus::Client& client,
                                                                     std::string& why_not) {
  v1::Request request;
  auto& list = *request.mutable_list_steady_states();
  list.set_source("experiment");
  list.set_limit(kSteadyStateLimit);
  try {
    const v1::Reply reply = call_daemon(client, request);
    const auto& records = reply.list_steady_states().steady_states();
    return std::vector<v1::SteadyStateRecord>(records.begin(), records.end());
  } catch (const bus::RequestError& e) {
    why_not = e.what();
    return std::nullopt;
  }
}

// "2 running, 1 failed": the cells the report leaves out, by state.
std::string left_out_text(const campaign::ReportCells& cells) {
  std::string text;
  for (const auto& [state, count] : cells.left_out)
    text += fmt::format("{}{} {}", text.empty() ? "" : ", ", count,
                        state == campaign::cell_state_name(campaign::CellState::kDone)
                            ? "done without mu_eff and phi"
                            : state);
  return text;
}

int campaign_report(const CampaignReportArgs& args) {
  bus::Client client = make_client(args.api);
  const v1::CampaignStatus status = client.get_campaign(args.campaign_id);
  campaign::CampaignReportOptions options;
  options.cohesion.min_reduced_pressure = args.min_reduced_pressure;
  const std::string title = fmt::format("campaign {} '{}'", status.id(), status.name());
  std::string why_not;
  const auto experiments = stored_experiments(client, why_not);
  const campaign::CampaignReport report = campaign::campaign_report(
      status, experiments.value_or(std::vector<v1::SteadyStateRecord>{}), options);
  if (report.cells.points.empty()) {
    std::cerr << "meniscus campaign report: " << title << " has no done cell yet ("
              << status.cells_size() << " cells: " << left_out_text(report.cells)
              << "); nothing to report\n";
    return 1;
  }
  const auto files = write_campaign_report(args.out, report, args.gnuplot);

  std::cout << fmt::format("{}: {} of {} cells done", title, report.cells.points.size(),
                           status.cells_size());
  if (report.cells.left_out_count() > 0)
    std::cout << fmt::format("; {} left out ({})", report.cells.left_out_count(),
                             left_out_text(report.cells));
  std::cout << "\n";
  if (experiments)
    std::cout << fmt::format(
        "experiment points: {} of the {} stored experiment steady states match its material\n",
        report.experiment_points, experiments->size());
  else
    std::cout << "experiment points: none (the daemon did not list steady states: " << why_not
              << ")\n";
  std::cout << fmt::format("Eq. 9 fitted over P* >= {:g}\n", args.min_reduced_pressure)
            << cohesion_text(report, options.cohesion.coordination);
  for (const auto& figure : report.figures)
    std::cout << fmt::format("  {}.png, .svg, .csv{}\n",
                             (std::filesystem::path(args.out) / figure.name).string(),
                             figure.empty() ? " (no data)" : "");
  std::cout << "  " << files.back().string() << "\n";
  return 0;
}

}  // namespace

void add_campaign_report(CLI::App& campaign_group, Context& context) {
  CLI::App* cmd = campaign_group.add_subcommand(
      "report",
      "the seed paper's Fig. 6a, 6b, 8 and 9 (PNG, SVG, CSV) and the cohesion table of a campaign");
  const auto args = std::make_shared<CampaignReportArgs>();
  cmd->add_option("id", args->campaign_id, "campaign id")->required();
  cmd->add_option("--out", args->out, "folder to write into")->required();
  cmd->add_option("--gnuplot", args->gnuplot, "the gnuplot program")->capture_default_str();
  cmd->add_option("--min-reduced-pressure", args->min_reduced_pressure,
                  "fit Eq. 9 over P* at or above this (the paper finds it holds from 2)")
      ->capture_default_str();
  set_daemon_callback(*cmd, context, args->api, "campaign report",
                      [args] { return campaign_report(*args); });
}

}  // namespace meniscus::cli
