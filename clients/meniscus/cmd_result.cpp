// `meniscus result JOB [--json|--csv]`: the summary of a done job (--json: the summary.json of
// `meniscus run`; --csv: its timeseries.csv). Exit 1 with one line while there is no result.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "client_common.hpp"
#include "meniscus/runner/output.hpp"
#include "meniscus/runner/series.hpp"
#include "subcommands.hpp"

namespace meniscus::cli {
namespace {

struct ResultArgs {
  ApiOptions api;
  std::uint64_t job_id = 0;
  bool json = false;
  bool csv = false;
  std::uint32_t max_points = 0;
};

void print_table(const v1::Job& job, const v1::Summary& s) {
  std::cout << fmt::format("job {} ({}): {}\n", job.id(), job.name(), s.status());
  std::cout << fmt::format("  mu_eff            {:.5f} +- {:.5f}\n", s.mu_eff(), s.mu_eff_err());
  std::cout << fmt::format("  solid_fraction    {:.5f} +- {:.5f}\n", s.solid_fraction(),
                           s.solid_fraction_err());
  std::cout << fmt::format("  coordination      {:.4f}\n", s.coordination());
  std::cout << fmt::format("  inertial_number   {:.4g}\n", s.inertial_number());
  if (s.has_reduced_pressure()) {
    std::cout << fmt::format("  reduced_pressure  {:.4g}\n", s.reduced_pressure());
  }
  std::cout << fmt::format("  normal_stress_pa  {:.4g}\n", s.normal_stress_pa());
  std::cout << fmt::format("  shear_rate_per_s  {:.4g}\n", s.shear_rate_per_s());
  std::cout << fmt::format(
      "  particles {}, steps {}, strain {:.3g} (steady from {:.3g}), {:.1f} s\n", s.particles(),
      s.steps(), s.strain(), s.steady_from_strain(), s.wall_s());
  if (!job.accuracy_model().empty())
    std::cout << fmt::format("  accuracy target resolved with the {}\n", job.accuracy_model());
}

int show(const ResultArgs& args) {
  bus::Client client = make_client(args.api);
  const v1::GetResultReply result = client.get_result(args.job_id, args.csv, args.max_points);
  if (args.json) {
    std::cout << runner::summary_to_json(result.summary()) << "\n";
  } else if (args.csv) {
    std::vector<runner::SeriesRow> rows;
    rows.reserve(result.series_size());
    for (const auto& point : result.series()) rows.push_back(runner::series_row(point));
    runner::write_series_csv(std::cout, rows);
  } else {
    print_table(result.job(), result.summary());
  }
  return 0;
}

}  // namespace

void register_result(CLI::App& app, Context& context) {
  auto args = std::make_shared<ResultArgs>();
  CLI::App* cmd = app.add_subcommand("result", "print the result of a done job");
  cmd->add_option("job", args->job_id, "job id")->required();
  auto* json = cmd->add_flag("--json", args->json, "the summary.json fields");
  auto* csv = cmd->add_flag("--csv", args->csv, "the time series (timeseries.csv)");
  json->excludes(csv);
  cmd->add_option("--max-points", args->max_points, "--csv: thin the series to this many rows")
      ->needs(csv);
  set_daemon_callback(*cmd, context, args->api, "result", [args] { return show(*args); });
}

}  // namespace meniscus::cli
