// `meniscus compare [RUN] [--json] [--follow [--idle-timeout S]]`: the comparisons of a run with
// the simulations (all runs without RUN). --json prints a list of meniscus.v1.Comparison objects
// (protobuf JSON); --follow prints the comparisons published on compare/<run_id> as they come.
#include <fmt/format.h>

#include <chrono>
#include <iostream>
#include <memory>

#include "client_common.hpp"
#include "meniscus/proto/json.hpp"
#include "subcommands.hpp"

namespace meniscus::cli {
namespace {

struct CompareArgs {
  ApiOptions api;
  std::uint64_t run_id = 0;
  bool json = false;
  bool follow = false;
  double idle_timeout_s = 0;  // --follow: stop after this long without a comparison (0 = never)
};

// Each value is shown as "value ± statistical ± systematic" (the experiment's calibration budget,
// the simulation's predicted bias); z combines all four, and the last columns name the largest.
std::string table_header() {
  return fmt::format(
      "{:>4} {:>12} {:>9} {:>6}  {:>24} {:>24} {:>7}  {:>24} {:>24} {:>7}  {:<22} {:<22} {}", "run",
      "block", "I", "P*", "mu_eff exp ± stat ± sys", "mu_eff sim ± stat ± bias", "z_mu",
      "phi exp ± stat ± sys", "phi sim ± stat ± bias", "z_phi", "dominant (mu_eff)",
      "dominant (phi)", "simulation");
}

std::string with_errors(double value, double statistical, double systematic) {
  return fmt::format("{:.4f} ± {:.4f} ± {:.4f}", value, statistical, systematic);
}

// "Annular shear ... / Flow steps 1 / interval 5" -> "interval 5": the table keeps the step.
std::string short_block(const std::string& block) {
  const auto slash = block.rfind(" / ");
  return slash == std::string::npos ? block : block.substr(slash + 3);
}

std::string table_row(const v1::Comparison& c) {
  const std::string source =
      c.simulation_source() == "measured"
          ? fmt::format("measured (job {})", c.job_id())
          : fmt::format("interpolated ({}, {} jobs)", c.method(), c.job_ids_size());
  const auto& e = c.experiment();
  const auto& m = c.simulation();
  return fmt::format(
      "{:>4} {:>12} {:>9.3g} {:>6}  {:>24} {:>24} {:>+7.2f}  {:>24} {:>24} {:>+7.2f}  {:<22} "
      "{:<22} {}",
      c.run_id(), short_block(c.block()), c.inertial_number(),
      c.has_reduced_pressure() ? fmt::format("{:.3g}", c.reduced_pressure()) : "dry",
      with_errors(e.mu_eff(), e.mu_eff_err(), e.mu_eff_systematic()),
      with_errors(m.mu_eff(), m.mu_eff_err(), m.mu_eff_systematic()), c.z_mu_eff(),
      with_errors(e.solid_fraction(), e.solid_fraction_err(), e.solid_fraction_systematic()),
      with_errors(m.solid_fraction(), m.solid_fraction_err(), m.solid_fraction_systematic()),
      c.z_solid_fraction(), c.dominant_uncertainty_mu_eff(),
      c.dominant_uncertainty_solid_fraction(), source);
}

int list(const CompareArgs& args) {
  v1::Request request;
  request.mutable_list_comparisons()->set_run_id(args.run_id);
  const v1::Reply reply = call_daemon(args.api, std::move(request));
  const auto& comparisons = reply.list_comparisons().comparisons();
  if (args.json) {
    print_json_list(comparisons);
    return 0;
  }
  if (comparisons.empty()) {
    std::cout << "no comparisons"
              << (args.run_id != 0 ? fmt::format(" for run {}", args.run_id) : "") << " yet\n";
    return 0;
  }
  std::cout << table_header() << "\n";
  for (const auto& c : comparisons) std::cout << table_row(c) << "\n";
  return 0;
}

int follow(const CompareArgs& args) {
  bus::EventSubscriber events = make_subscriber(args.api);
  events.subscribe(args.run_id != 0 ? fmt::format("compare/{}", args.run_id) : "compare/");
  if (!args.json) std::cout << table_header() << "\n" << std::flush;
  auto last = std::chrono::steady_clock::now();
  const auto idle = std::chrono::duration<double>(args.idle_timeout_s);
  while (args.idle_timeout_s <= 0 || std::chrono::steady_clock::now() - last < idle) {
    const auto event = events.receive(std::chrono::milliseconds(200));
    if (!event || !event->event.has_comparison()) continue;
    last = std::chrono::steady_clock::now();
    const auto& c = event->event.comparison();
    std::cout << (args.json ? proto::to_json(c) : table_row(c)) << "\n" << std::flush;
  }
  return 0;
}

}  // namespace

void register_compare(CLI::App& app, Context& context) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* cmd = app.add_subcommand(
      "compare", "experiment steady states of a run beside the simulations (the twin)");
  cmd->add_option("run", args->run_id, "experiment run id (all runs when omitted)");
  cmd->add_flag("--json", args->json, "a list of comparison objects (protobuf JSON)");
  auto* follow_flag =
      cmd->add_flag("--follow", args->follow, "print comparisons as meniscusd publishes them");
  cmd->add_option("--idle-timeout", args->idle_timeout_s,
                  "--follow: stop after this many seconds without a comparison (0 = never)")
      ->needs(follow_flag);
  set_daemon_callback(
      *cmd, context, args->api, "compare",
      [args] { return args->follow ? follow(*args) : list(*args); }, /*with_events=*/true);
}

}  // namespace meniscus::cli
