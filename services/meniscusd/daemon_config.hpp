#pragma once
// meniscusd's settings: command-line flags, which a --config file (CLI11 INI/TOML, keys are the
// long flag names) can also give.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <string>

#include "meniscus/scene/step_limits.hpp"
#include "slurm_commands.hpp"

namespace meniscus::daemon {

struct DaemonConfig {
  std::string db_path = "./meniscus.db";
  std::string api_endpoint;     // default bus::kDefaultApiEndpoint
  std::string events_endpoint;  // default bus::kDefaultEventsEndpoint
  int workers = 1;              // default: cores - 1, at least 1
  std::string log_level = "info";
  // The dashboard's HTTP server, HOST:PORT (empty: none).
  std::string http;
  // "on": measure the cost calibration of the machine that runs the jobs when none is stored.
  std::string calibrate = "on";
  // A server key pair (`meniscus keys new`): CURVE on the api and the events, clients allowed by
  // the keys in the database. Empty: no CURVE, which only loopback endpoints accept.
  std::string curve_secret;

  // Jobs.
  int threads_per_job = 1;
  double checkpoint_interval_s = 60;     // wall time between checkpoints of a running job
  double progress_interval_s = 0.25;     // between two job/<id>/progress events of a job
  double progress_store_interval_s = 2;  // between two progress updates in the database

  // Limits; a request over one gets an Error naming it.
  std::uint32_t max_particles = 100000;
  std::uint64_t max_steps = scene::kDefaultMaxSteps;  // of the sheared run and the preparation
  std::uint32_t max_queued_per_client = 100;
  std::uint32_t max_campaign_cells = 1000;  // the paper's grid is 6 P* x 6 I x 3-5 liquids

  // Where jobs run: "local" (the worker pool) or "slurm" (each job an sbatch job whose worker
  // reads and writes its folder on the spool).
  std::string executor = "local";
  std::string spool;  // default: the database's path + ".spool"
  SlurmSettings slurm;
  int slurm_max_attempts = 5;  // submissions of one job that stopped without an outcome
  double slurm_poll_interval_s = 1.0;
  std::string worker_command;  // the program the batch script runs; default: this meniscusd

  // The twin's comparator: auto-simulation preset and the matching tolerances.
  std::string auto_simulate = "off";  // "quick", "standard" or "off"
  double match_friction_abs = 0.01;
  double match_diameter_rel = 0.05;
  double match_density_rel = 0.05;
  double match_liquid_content_rel = 0.10;
  double match_surface_tension_rel = 0.10;
  double match_reduced_pressure_rel = 0.10;
  double match_inertial_number_rel = 0.20;
  double match_max_bracket_ratio = 10.0;
};

int default_worker_count();

// Adds every flag (and --config) to `app`, bound to `config`, with its default.
void add_daemon_options(CLI::App& app, DaemonConfig& config);

}  // namespace meniscus::daemon
