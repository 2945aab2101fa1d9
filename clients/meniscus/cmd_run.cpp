// `meniscus run SCENE.json [--out DIR] [--threads N] [--max-steps N]`: one scene, locally, no
// daemon.
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <charconv>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "meniscus/accuracy/calibration_cache.hpp"
#include "meniscus/accuracy/model.hpp"
#include "meniscus/common/atomic_file.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/runner/output.hpp"
#include "meniscus/runner/runner.hpp"
#include "meniscus/scene/scene_io.hpp"
#include "meniscus/scene/step_limits.hpp"
#include "progress_bar.hpp"
#include "subcommands.hpp"

namespace meniscus::cli {

namespace {

struct RunArgs {
  std::string scene;
  std::string out = "out";
  int threads = 1;
  bool quiet = false;
  bool energy_audit = false;
  std::uint64_t max_steps = scene::kDefaultMaxSteps;
};

// The output folder, made if missing and proven writable before the run, so that a simulation
// is never lost for want of a place to put it. Throws FileWriteError naming the folder.
void prepare_output_folder(const std::filesystem::path& dir) {
  std::error_code error;
  if (std::filesystem::exists(dir, error) && !std::filesystem::is_directory(dir, error))
    throw FileWriteError(dir, "it exists and is not a folder");
  std::filesystem::create_directories(dir, error);
  if (error) throw FileWriteError(dir, "cannot create the folder: " + error.message());
  const std::filesystem::path probe = dir / ".meniscus-write-check";
  try {
    write_file_atomically(probe, "meniscus run checks that it can write here\n");
  } catch (const FileWriteError& e) {
    throw FileWriteError(dir, e.reason());  // the folder is what the user named
  }
  std::filesystem::remove(probe, error);
}

// summary.json last: its presence says the run's files are complete.
void write_outputs(const std::filesystem::path& dir, const runner::RunResult& result) {
  std::ostringstream csv;
  runner::write_series_csv(csv, result.series);
  write_file_atomically(dir / "timeseries.csv", csv.str());
  if (!result.morphology_series.empty()) {
    std::ostringstream morphology;
    runner::write_morphology_csv(morphology, result.morphology_series);
    write_file_atomically(dir / "morphology.csv", morphology.str());
  }
  write_file_atomically(dir / "summary.json", runner::summary_to_json(result.summary) + "\n");
}

// An accuracy target is resolved into the configuration that is cheapest here, so the shipped
// model's CPU costs are replaced by this machine's cached calibration when there is one.
v1::CostAndErrorModel model_for_this_machine() {
  const auto cached = accuracy::load_this_machines_calibration();
  const auto priced = accuracy::pricing_model(accuracy::default_model(), cached);
  if (!cached.note.empty()) std::cerr << "meniscus run: " << cached.note << "\n";
  std::cerr << "meniscus run: accuracy target priced with " << priced.calibration << "\n";
  return priced.model;
}

// A count that fits 64 bits: CLI11 alone would wrap "-5" round to 2^64 - 5 and clip 1e30 to 2^64.
const CLI::Validator kWholePositiveNumber(
    [](const std::string& text) -> std::string {
      std::uint64_t value = 0;
      const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
      if (error != std::errc{} || end != text.data() + text.size() || value == 0)
        return "must be a whole number from 1 to 2^64 - 1 (got " + text + ")";
      return "";
    },
    "UINT>0");

int run(const RunArgs& args) {
  const bool terminal = isatty(STDERR_FILENO) != 0;
  ProgressPrinter printer(terminal);
  runner::RunOptions options;
  options.threads = args.threads;
  options.energy_audit = args.energy_audit;
  options.max_steps = args.max_steps;
  options.progress_interval_s = terminal ? 0.25 : 5.0;
  if (!args.quiet) options.on_progress = [&](const runner::Progress& p) { printer.update(p); };
  try {
    const v1::Scene scene = scene::load_scene_file(args.scene);
    prepare_output_folder(args.out);
    if (scene.has_accuracy()) options.accuracy_model = model_for_this_machine();
    const runner::RunResult result = runner::run_scene(scene, options);
    printer.finish();
    write_outputs(args.out, result);
    std::cout << runner::summary_to_json(result.summary) << "\n";
    std::cerr << "wrote " << (std::filesystem::path(args.out) / "summary.json").string()
              << " and timeseries.csv\n";
    return 0;
  } catch (const InputError& e) {
    printer.finish();
    if (e.field() == "max_steps")
      std::cerr << "meniscus run: refused: " << e.what() << " (--max-steps raises it)\n";
    else
      std::cerr << "meniscus run: bad scene: " << e.what() << "\n";
    return 2;
  } catch (const NumericalError& e) {
    printer.finish();
    std::cerr << "meniscus run: numerical failure: " << e.what() << "\n";
    v1::Summary failed;
    failed.set_status(std::string("numerical failure: ") + e.what());
    try {
      write_file_atomically(std::filesystem::path(args.out) / "summary.json",
                            runner::summary_to_json(failed) + "\n");
    } catch (const FileWriteError& write_error) {
      std::cerr << "meniscus run: " << write_error.what() << ": " << write_error.reason() << "\n";
    }
    return 3;
  } catch (const FileWriteError& e) {
    printer.finish();
    std::cerr << "meniscus run: " << e.what() << ": " << e.reason() << "\n";
    return 1;
  }
}

}  // namespace

void register_run(CLI::App& app, Context& context) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "run a scene locally (no daemon)");
  cmd->add_option("scene", args->scene, "scene file (protobuf JSON)")->required();
  cmd->add_option("--out", args->out, "output folder for summary.json and timeseries.csv")
      ->capture_default_str();
  cmd->add_option("--threads", args->threads, "threads for the force computation")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cmd->add_option("--max-steps", args->max_steps,
                  "refuse a scene whose sheared run or preparation needs more time steps")
      ->check(kWholePositiveNumber)
      ->capture_default_str();
  cmd->add_flag("--quiet", args->quiet, "no progress output");
  cmd->add_flag("--energy-audit", args->energy_audit,
                "book the energy balance of the sheared run (slower; for stability checks)");
  cmd->callback([args, &context] { context.exit_code = run(*args); });
}

}  // namespace meniscus::cli
