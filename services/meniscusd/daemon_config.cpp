#include "daemon_config.hpp"

#include <algorithm>
#include <thread>

#include "meniscus/bus/endpoints.hpp"

namespace meniscus::daemon {

int default_worker_count() {
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  return std::max(1, cores - 1);  // one core stays for the api, the writer and the machine
}

void add_daemon_options(CLI::App& app, DaemonConfig& config) {
  config.api_endpoint = bus::kDefaultApiEndpoint;
  config.events_endpoint = bus::kDefaultEventsEndpoint;
  config.workers = default_worker_count();

  app.set_config("--config", "", "read options from FILE (INI or TOML; keys are the flag names)");
  app.add_option("--db", config.db_path, "SQLite database file")->capture_default_str();
  app.add_option("--api", config.api_endpoint, "ZeroMQ endpoint of the request socket (ROUTER)")
      ->capture_default_str();
  app.add_option("--events", config.events_endpoint, "ZeroMQ endpoint of the event socket (PUB)")
      ->capture_default_str();
  app.add_option("--curve-secret,--curve_secret", config.curve_secret,
                 "the server's key pair (a NAME.key of `meniscus keys new`): authenticate every "
                 "client by CURVE against the keys `meniscus keys allow` stored in the database; "
                 "needed to bind an address other than loopback");
  app.add_option("--http", config.http,
                 "serve the dashboard (page /, JSON /api/, events /events) on HOST:PORT, e.g. "
                 "127.0.0.1:8080; loopback only: it has no authentication yet");
  // A number with its default shown and the range it must lie in.
  const auto ranged = [&](const char* name, auto& value, const char* help, auto low, auto high) {
    app.add_option(name, value, help)->capture_default_str()->check(CLI::Range(low, high));
  };
  ranged("--workers", config.workers, "simulations run at once", 1, 1024);
  app.add_option("--log-level", config.log_level, "trace, debug, info, warn, error")
      ->capture_default_str()
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}));
  ranged("--threads-per-job", config.threads_per_job, "threads of one simulation", 1, 1024);
  // The last one given wins, so that a test harness's "off" can be overridden.
  app.add_option("--calibrate", config.calibrate,
                 "on: measure the cost calibration of the machine (or Slurm partition) that runs "
                 "the jobs when the database has none (the benchmark of `meniscus calibrate`, in "
                 "the background); off: price with the stored one, else the cached or shipped one")
      ->capture_default_str()
      ->check(CLI::IsMember({"on", "off"}))
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  ranged("--checkpoint-interval", config.checkpoint_interval_s,
         "seconds of wall time between checkpoints of a running job (0 = only on stop)", 0.0, 1e6);
  ranged("--progress-interval", config.progress_interval_s,
         "seconds between two progress events of a job", 0.01, 3600.0);
  ranged("--progress-store-interval", config.progress_store_interval_s,
         "seconds between two progress updates of a job in the database", 0.0, 3600.0);
  // CLI11 would read "-5" into an unsigned limit as a huge number: the ranges refuse it.
  ranged("--max-particles", config.max_particles, "limit: grains of one scene", 1u, 100000000u);
  ranged("--max-steps", config.max_steps, "limit: time steps of one sheared run", std::uint64_t{1},
         std::uint64_t{1} << 62);
  ranged("--max-queued-per-client", config.max_queued_per_client,
         "limit: queued jobs of one client (of one key with CURVE)", 1u, 10000000u);
  ranged("--max-campaign-cells", config.max_campaign_cells,
         "limit: cells of one campaign (its jobs count here, not in the queue limit)", 1u,
         1000000u);

  app.add_option("--executor", config.executor,
                 "where jobs run: local (this machine's workers) or slurm (sbatch)")
      ->capture_default_str()
      ->check(CLI::IsMember({"local", "slurm"}));
  app.add_option("--spool", config.spool,
                 "folder of the jobs' files (slurm: on a filesystem the compute nodes share; "
                 "default: the database path + .spool)");
  app.add_option("--slurm-partition", config.slurm.partition, "sbatch --partition");
  app.add_option("--slurm-account", config.slurm.account, "sbatch --account");
  ranged("--slurm-cpus-per-job", config.slurm.cpus_per_job,
         "sbatch --cpus-per-task, and the job's threads", 1, 1024);
  ranged("--slurm-time-margin", config.slurm.time_limit_margin,
         "time limit = quoted CPU time / cpus x this margin", 1.0, 100.0);
  ranged("--slurm-min-time", config.slurm.min_time_limit_min,
         "the shortest time limit asked for, minutes", 1, 525600);
  app.add_option("--slurm-sbatch-line", config.slurm.extra_sbatch_lines,
                 "an extra line for every batch script, e.g. \"#SBATCH --qos=short\" (repeat)");
  app.add_option("--slurm-bin-dir", config.slurm.command_prefix,
                 "folder of sbatch, squeue, scontrol and scancel (default: from PATH)");
  ranged("--slurm-max-attempts", config.slurm_max_attempts,
         "submissions of a job that Slurm stopped before it finished", 1, 100);
  ranged("--slurm-poll-interval", config.slurm_poll_interval_s,
         "seconds between two looks at the spool and the queue", 0.1, 600.0);
  app.add_option("--worker-command", config.worker_command,
                 "the meniscusd that compute nodes run (default: this one)");

  // The twin. Both spellings, so that a config file may say auto_simulate = "quick".
  app.add_option("--auto-simulate,--auto_simulate", config.auto_simulate,
                 "simulate an experiment state no simulation covers: quick, standard or off")
      ->capture_default_str()
      ->check(CLI::IsMember({"quick", "standard", "off"}));
  const auto tolerance = [&](const char* name, double& value, const char* help) {
    app.add_option(name, value, help)->capture_default_str()->check(CLI::NonNegativeNumber);
  };
  tolerance("--match-friction-abs", config.match_friction_abs,
            "comparator: largest |friction difference| of the same material");
  tolerance("--match-diameter-rel", config.match_diameter_rel,
            "comparator: relative tolerance on the grain diameter");
  tolerance("--match-density-rel", config.match_density_rel,
            "comparator: relative tolerance on the grain density");
  tolerance("--match-liquid-content-rel", config.match_liquid_content_rel,
            "comparator: relative tolerance on the liquid content");
  tolerance("--match-surface-tension-rel", config.match_surface_tension_rel,
            "comparator: relative tolerance on the surface tension");
  tolerance("--match-reduced-pressure-rel", config.match_reduced_pressure_rel,
            "comparator: relative tolerance on P*");
  tolerance("--match-inertial-number-rel", config.match_inertial_number_rel,
            "comparator: a simulation this close in I is used as measured");
  tolerance("--match-max-bracket-ratio", config.match_max_bracket_ratio,
            "comparator: bracketing simulations at most this factor from the experiment's I");
}

}  // namespace meniscus::daemon
