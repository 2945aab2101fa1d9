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
  app.add_option("--workers", config.workers, "simulations run at once")
      ->capture_default_str()
      ->check(CLI::Range(1, 1024));
  app.add_option("--log-level", config.log_level, "trace, debug, info, warn, error")
      ->capture_default_str()
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}));
  app.add_option("--threads-per-job", config.threads_per_job, "threads of one simulation")
      ->capture_default_str()
      ->check(CLI::Range(1, 1024));
  app.add_option("--checkpoint-interval", config.checkpoint_interval_s,
                 "seconds of wall time between checkpoints of a running job (0 = only on stop)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e6));
  app.add_option("--progress-interval", config.progress_interval_s,
                 "seconds between two progress events of a job")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 3600.0));
  app.add_option("--progress-store-interval", config.progress_store_interval_s,
                 "seconds between two progress updates of a job in the database")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 3600.0));
  app.add_option("--max-particles", config.max_particles, "limit: grains of one scene")
      ->capture_default_str();
  app.add_option("--max-steps", config.max_steps, "limit: time steps of one sheared run")
      ->capture_default_str();
  app.add_option("--max-queued-per-client", config.max_queued_per_client,
                 "limit: queued jobs of one client")
      ->capture_default_str();
}

}  // namespace meniscus::daemon
