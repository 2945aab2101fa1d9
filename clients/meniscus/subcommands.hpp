#pragma once
// Each subcommand lives in its own cmd_*.cpp and registers itself on the CLI11 app here.
// A subcommand's callback sets `exit_code` (0 ok, 1 not ready/failed request, 2 bad input,
// 3 numerical failure).
#include <CLI/CLI.hpp>

namespace meniscus::cli {

struct Context {
  int exit_code = 0;
};

void register_run(CLI::App& app, Context& context);
void register_submit(CLI::App& app, Context& context);
void register_watch(CLI::App& app, Context& context);
void register_jobs(CLI::App& app, Context& context);
void register_result(CLI::App& app, Context& context);
void register_cancel(CLI::App& app, Context& context);
void register_inspect(CLI::App& app, Context& context);
void register_acquire(CLI::App& app, Context& context);
void register_runs(CLI::App& app, Context& context);
void register_steady(CLI::App& app, Context& context);
void register_report(CLI::App& app, Context& context);
void register_compare(CLI::App& app, Context& context);
void register_study(CLI::App& app, Context& context);  // `study accuracy`
void register_model(CLI::App& app, Context& context);  // `model push`, `model list`
void register_campaign(CLI::App& app, Context& context);
// Further subcommands (submit, watch, jobs, result, cancel, acquire, inspect, runs, steady,
// compare, report, study) declare their register_* function here.

}  // namespace meniscus::cli
