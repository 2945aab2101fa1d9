// `meniscus`: the one command-line client. Subcommands are registered from their own files.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <exception>
#include <iostream>

#include "subcommands.hpp"

int main(int argc, char** argv) {
  // Logs go to stderr: stdout carries results (ids, JSON, tables) that scripts read.
  spdlog::set_default_logger(spdlog::stderr_color_mt("meniscus"));
  CLI::App app{"meniscus: a digital twin for the rheology of wet granular materials"};
  app.require_subcommand(1);
  std::string log_level = "warn";
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error")
      ->capture_default_str();
  app.parse_complete_callback([&] { spdlog::set_level(spdlog::level::from_str(log_level)); });

  meniscus::cli::Context context;
  namespace cli = meniscus::cli;
  // In this order in --help.
  for (cli::RegisterCommand* add :
       {cli::register_run,      cli::register_submit,    cli::register_watch,
        cli::register_jobs,     cli::register_result,    cli::register_cancel,
        cli::register_inspect,  cli::register_acquire,   cli::register_runs,
        cli::register_steady,   cli::register_report,    cli::register_compare,
        cli::register_study,    cli::register_model,     cli::register_scene,
        cli::register_campaign, cli::register_calibrate, cli::register_priority,
        cli::register_keys,     cli::register_morphology})
    add(app, context);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const std::exception& e) {
    std::cerr << "meniscus: " << e.what() << "\n";
    return 1;
  }
  return context.exit_code;
}
