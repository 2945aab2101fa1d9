// `meniscus report [--out DIR] [--db PATH] [--material TEXT] [--liquid-content X]`: the twin's
// figures (PNG and SVG through gnuplot), the CSV behind each, and an index.html, from the
// steady states and comparisons in the database (read-only; fine while meniscusd runs).
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "client_common.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/storage/database.hpp"
#include "meniscus/storage/twin_store.hpp"
#include "meniscus/twin/report_data.hpp"
#include "meniscus/twin/stored_points.hpp"
#include "report_writer.hpp"
#include "subcommands.hpp"

namespace meniscus::cli {
namespace {

struct ReportArgs {
  std::string out = "report";
  std::string db = "./meniscus.db";
  std::string material;
  std::optional<double> liquid_content;
  std::string gnuplot = "gnuplot";
};

bool liquid_content_selected(const twin::SteadyPoint& p, const std::optional<double>& wanted) {
  if (!wanted) return true;
  if (*wanted == 0) return p.material.liquid_content == 0;
  return std::abs(p.material.liquid_content - *wanted) <= 0.1 * *wanted;
}

int report(const ReportArgs& args) {
  if (!std::filesystem::exists(args.db)) throw InputError("--db", "no database at " + args.db);
  storage::OpenOptions read_only;
  read_only.read_only = true;
  storage::Database db = storage::Database::open(args.db, read_only);
  storage::TwinStore store(db);
  const auto rows = store.steady_states({});
  const auto points = twin::steady_points(rows);

  std::vector<twin::SteadyPoint> experiments, simulations;
  for (const auto& p : points) {
    if (p.source == twin::Source::kExperiment &&
        p.material_name.find(args.material) != std::string::npos &&
        liquid_content_selected(p, args.liquid_content))
      experiments.push_back(p);
  }
  // Simulations of a selected material: by name, or matching a selected experiment's material.
  for (const auto& p : points) {
    if (p.source != twin::Source::kSimulation || !liquid_content_selected(p, args.liquid_content))
      continue;
    bool selected =
        args.material.empty() || p.material_name.find(args.material) != std::string::npos;
    for (const auto& e : experiments)
      selected = selected || twin::same_material(e.material, p.material, {});
    if (selected) simulations.push_back(p);
  }
  std::vector<v1::Comparison> comparisons;
  std::vector<twin::Comparison> compared;
  for (const auto& c : store.comparisons()) {
    const bool selected = std::any_of(experiments.begin(), experiments.end(), [&](const auto& e) {
      return e.steady_state_id == c.experiment_steady_state_id();
    });
    if (!selected) continue;
    comparisons.push_back(c);
    compared.push_back(twin::comparison_from_message(c));
  }

  const auto figures = twin::report_figures(experiments, simulations, compared);
  const std::string heading = fmt::format(
      "{} experiment and {} simulation steady states, {} comparisons, from {}{}{}.",
      experiments.size(), simulations.size(), comparisons.size(), args.db,
      args.material.empty() ? "" : ", material '" + args.material + "'",
      args.liquid_content ? fmt::format(", liquid content {:g}", *args.liquid_content) : "");
  const ReportFiles files = write_report(args.out, figures, comparisons, heading, args.gnuplot);
  std::cout << heading << "\n";
  for (const auto& figure : figures)
    std::cout << fmt::format("  {}.png, .svg, .csv{}\n", figure.name,
                             figure.empty() ? " (no data yet)" : "");
  std::cout << "report: " << std::filesystem::absolute(files.index).string() << "\n";
  return 0;
}

}  // namespace

void register_report(CLI::App& app, Context& context) {
  auto args = std::make_shared<ReportArgs>();
  CLI::App* cmd = app.add_subcommand(
      "report", "figures (PNG, SVG), their CSV and an index.html of the twin's data");
  cmd->add_option("--out", args->out, "folder to write into")->capture_default_str();
  cmd->add_option("--db", args->db, "the meniscusd database (read only)")->capture_default_str();
  cmd->add_option("--material", args->material,
                  "only samples whose name contains this text (and their simulations)");
  cmd->add_option("--liquid-content", args->liquid_content,
                  "only this liquid content (within 10 %; 0 = dry)");
  cmd->add_option("--gnuplot", args->gnuplot, "the gnuplot program")->capture_default_str();
  set_client_callback(*cmd, context, "report", [args] { return report(*args); });
}

}  // namespace meniscus::cli
