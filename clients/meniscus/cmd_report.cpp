// `meniscus report [--out DIR] [--db PATH] [--material TEXT] [--liquid-content X]`: the twin's
// figures (PNG and SVG through gnuplot), the CSV behind each, and an index.html, from the
// steady states and comparisons in the database (read-only; fine while meniscusd runs).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "client_common.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/storage/database.hpp"
#include "meniscus/storage/job_store.hpp"
#include "meniscus/storage/tomography_store.hpp"
#include "meniscus/storage/twin_store.hpp"
#include "meniscus/twin/morphology_figures.hpp"
#include "meniscus/twin/report_data.hpp"
#include "meniscus/twin/report_selection.hpp"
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

// As the report selects steady states (twin::select_for_report): a name that contains
// --material, the liquid content of --liquid-content.
bool tomography_selected(const v1::TomographyMorphology& t, const ReportArgs& args) {
  const bool named = twin::material_matches(t.name(), args.material) ||
                     twin::material_matches(t.material(), args.material);
  return named && twin::liquid_content_matches(twin::liquid_content_of(t), args.liquid_content);
}

// Fig. 4: the stored tomography volumes, and the selected simulations whose summary has a
// morphology (averaged over the steady window of their steady-state row).
std::vector<twin::FigureData> morphology_figures(storage::Database& db,
                                                 std::span<const storage::StoredSteadyState> rows,
                                                 std::span<const twin::SteadyPoint> simulations,
                                                 const ReportArgs& args) {
  std::vector<v1::TomographyMorphology> volumes;
  for (auto& stored : storage::TomographyStore(db).list({}))
    if (tomography_selected(stored.morphology(), args))
      volumes.push_back(std::move(*stored.mutable_morphology()));
  std::vector<twin::SimulatedMorphologyRun> runs;
  storage::JobStore jobs(db);
  for (const twin::SteadyPoint& point : simulations) {
    const auto row = std::find_if(rows.begin(), rows.end(), [&](const auto& r) {
      return r.source == "simulation" && r.job_id == point.owner_id;
    });
    const auto summary = jobs.result_summary(point.owner_id);
    if (row == rows.end() || !summary || !summary->has_morphology()) continue;
    runs.push_back({fmt::format("job {}", point.owner_id), point.material.liquid_content,
                    row->from_strain, row->to_strain, summary->morphology()});
  }
  return twin::morphology_figures(volumes, runs);
}

int report(const ReportArgs& args) {
  if (!std::filesystem::exists(args.db)) throw InputError("--db", "no database at " + args.db);
  storage::OpenOptions read_only;
  read_only.read_only = true;
  storage::Database db = storage::Database::open(args.db, read_only);
  storage::TwinStore store(db);
  const auto rows = store.steady_states({});
  const auto points = twin::steady_points(rows);

  const twin::ReportSelection selection =
      twin::select_for_report(points, store.comparisons(), {args.material, args.liquid_content});
  const auto& experiments = selection.experiments;
  const auto& simulations = selection.simulations;
  const auto& comparisons = selection.comparisons;
  std::vector<twin::Comparison> compared;
  for (const auto& c : comparisons) compared.push_back(twin::comparison_from_message(c));

  auto figures = twin::report_figures(experiments, simulations, compared);
  const std::vector<twin::FigureData> morphology = morphology_figures(db, rows, simulations, args);
  figures.insert(figures.end(), morphology.begin(), morphology.end());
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
