// `meniscus calibrate [--json] [--cache FILE]`: measures this machine's CPU cost coefficients with
// the short benchmark (four runs on one thread) and caches them, so that local quotes and the
// configurations that `meniscus run` chooses for accuracy targets are priced for this machine.
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "meniscus/accuracy/calibration_cache.hpp"
#include "meniscus/accuracy/model.hpp"
#include "meniscus/runner/calibrate.hpp"
#include "subcommands.hpp"

namespace meniscus::cli {
namespace {

struct CalibrateArgs {
  bool json = false;
  std::string cache;  // empty: the machine's cache path
};

std::string coefficients_text(const v1::CostCalibration& c, const v1::CostAndErrorModel& shipped) {
  std::ostringstream out;
  out << "calibration: " << accuracy::describe(c) << "\n"
      << "cpu_s_per_particle_step " << c.cpu_s_per_particle_step() << " (" << std::setprecision(3)
      << c.cpu_s_per_particle_step() / shipped.cpu_s_per_particle_step() << "x shipped)\n"
      << std::setprecision(6) << "capillary_cost_factor " << c.capillary_cost_factor()
      << " (shipped " << shipped.capillary_cost_factor() << ")\n"
      << "viscous_bridge_cost_factor " << c.viscous_bridge_cost_factor() << " (shipped "
      << shipped.viscous_bridge_cost_factor() << ")\n"
      << "rolling_resistance_cost_factor " << c.rolling_resistance_cost_factor() << " (shipped "
      << shipped.rolling_resistance_cost_factor() << ")\n";
  return out.str();
}

int calibrate(const CalibrateArgs& args) {
  const auto path =
      args.cache.empty() ? accuracy::calibration_cache_path() : std::filesystem::path(args.cache);
  const v1::CostAndErrorModel shipped = accuracy::default_model();
  // Progress on stderr: with --json stdout carries only the calibration.
  std::cerr << "benchmark: four short runs on one thread\n";
  const v1::CostCalibration calibration =
      runner::measure_cost_calibration(shipped, [](const std::string& label, double cpu_s) {
        std::cerr << "  " << label << ": " << cpu_s << " CPU s" << std::endl;
      });
  accuracy::save_cached_calibration(path, calibration);
  std::cerr << "benchmark: " << calibration.benchmark_cpu_s() << " CPU s; cached in "
            << path.string() << "\n";
  std::cout << (args.json ? accuracy::calibration_to_json(calibration)
                          : coefficients_text(calibration, shipped));
  return 0;
}

}  // namespace

void register_calibrate(CLI::App& app, Context& context) {
  auto args = std::make_shared<CalibrateArgs>();
  const char* about =
      "measure this machine's CPU cost coefficients (a benchmark of seconds) and "
      "cache them for quotes";
  CLI::App* cmd = app.add_subcommand("calibrate", about);
  cmd->add_flag("--json", args->json, "print the calibration as JSON");
  cmd->add_option("--cache", args->cache,
                  "where to store it (default: $MENISCUS_CALIBRATION, else "
                  "$XDG_CACHE_HOME/meniscus/calibration.json, else "
                  "~/.cache/meniscus/calibration.json)");
  cmd->callback([args, &context] { context.exit_code = calibrate(*args); });
}

}  // namespace meniscus::cli
