#pragma once
// Each subcommand lives in its own cmd_*.cpp and registers itself on the CLI11 app here.
// A subcommand's callback sets `exit_code` (0 ok, 1 not ready/failed request, 2 bad input,
// 3 numerical failure).
#include <CLI/CLI.hpp>

namespace meniscus::cli {

struct Context {
  int exit_code = 0;
};

// Adds one subcommand (or a group: `study accuracy`; `model push`, `model list`; `scene auto`;
// `campaign submit`) to
// the app.
using RegisterCommand = void(CLI::App& app, Context& context);

RegisterCommand register_run, register_submit, register_watch, register_jobs, register_result,
    register_cancel, register_inspect, register_acquire, register_runs, register_steady,
    register_report, register_compare, register_study, register_model, register_scene,
    register_campaign, register_calibrate, register_priority, register_keys, register_morphology;

// `campaign report`, on the `campaign` group that register_campaign creates.
void add_campaign_report(CLI::App& campaign_group, Context& context);

}  // namespace meniscus::cli
