// meniscusd: the simulation job service. Wiring only; each part lives in its own file.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <google/protobuf/stubs/logging.h>

#include <cstring>
#include <optional>
#include <zmq.hpp>

#include "api_server.hpp"
#include "campaign_progress.hpp"
#include "campaign_requests.hpp"
#include "daemon_config.hpp"
#include "database_lock.hpp"
#include "event_publisher.hpp"
#include "http/dashboard_server.hpp"
#include "meniscus/bus/framing.hpp"
#include "job_finisher.hpp"
#include "machine_calibration.hpp"
#include "meniscus/storage/job_store.hpp"
#include "meniscus/storage/key_store.hpp"
#include "meniscus/storage/writer.hpp"
#include "network_exposure.hpp"
#include "request_handler.hpp"
#include "run_ingest.hpp"
#include "scheduler.hpp"
#include "shutdown_signal.hpp"
#include "slurm_calibration.hpp"
#include "slurm_executor.hpp"
#include "twin_comparator.hpp"
#include "twin_queries.hpp"
#include "worker_mode.hpp"
#include "worker_pool.hpp"
#include "zap_handler.hpp"

namespace {

using namespace meniscus;

// Jobs a previous run left queued or running go back to the queue; running ones first, and they
// resume from their last checkpoint.
void requeue_unfinished_jobs(const std::string& db_path, daemon::Scheduler& scheduler) {
  storage::Database reader = storage::Database::open(db_path);
  int interrupted = 0;
  const auto jobs = storage::JobStore(reader).unfinished_jobs();
  for (const auto& job : jobs) {
    const bool resumed = job.state == v1::JOB_STATE_RUNNING;
    interrupted += resumed ? 1 : 0;
    scheduler.enqueue(job.job_id, job.priority, resumed);
  }
  if (!jobs.empty()) {
    spdlog::info("{} unfinished jobs from the last run ({} interrupted while running)", jobs.size(),
                 interrupted);
  }
}

// How many keys may connect, for the start-up line.
std::size_t allowed_key_count(const std::string& db_path) {
  storage::Database reader = storage::Database::open(db_path);
  return storage::KeyStore(reader).list(false).size();
}

int serve(const daemon::DaemonConfig& config, daemon::ShutdownSignal& shutdown) {
  daemon::check_network_exposure(config);
  std::optional<bus::CurveKeyPair> curve;
  if (!config.curve_secret.empty()) curve = daemon::read_server_key(config.curve_secret);
  const daemon::DatabaseLock lock(config.db_path, config.api_endpoint);
  std::optional<daemon::HttpAddress> http;
  if (!config.http.empty()) {
    http = daemon::parse_http_address(config.http);
    daemon::require_loopback(*http);
  }
  storage::Writer writer(config.db_path);  // opens and migrates
  zmq::context_t context(1);
  std::optional<daemon::ZapHandler> zap;
  if (curve) {
    zap.emplace(context, config.db_path);  // before the sockets it authenticates for
    zap->start();
  }
  daemon::Scheduler scheduler;
  daemon::EventLog event_log;  // what the dashboard's streams resume from
  daemon::EventPublisher events(context, config.events_endpoint, curve);
  if (http) {
    events.set_tap([&event_log](const std::string& topic, const v1::Event& event) {
      event_log.append(topic, event);
    });
  }
  daemon::RunIngest runs(config.db_path, writer, &events);
  const bool on_slurm = config.executor == "slurm";
  daemon::MachineCalibration calibration(
      config, writer, on_slurm ? daemon::benchmark_on_slurm(config) : daemon::benchmark_here());
  calibration.start();  // measures in the background when none is stored
  daemon::RequestHandler handler(config, writer, scheduler, &runs);
  handler.set_calibration(&calibration);
  handler.set_curve(curve.has_value());
  daemon::TwinQueries twin_queries(config.db_path);
  handler.set_twin_queries(&twin_queries);
  daemon::CampaignProgress campaign_progress(config, &events);
  daemon::CampaignRequests campaign_requests(config, writer, scheduler, campaign_progress,
                                             &calibration);
  handler.set_campaign_requests(&campaign_requests);
  daemon::TwinComparator comparator(config, writer, events, [&handler](const v1::Request& r) {
    return handler.handle(r, daemon::Peer{"meniscusd-twin", ""});
  });
  comparator.backfill_simulation_steady_states();
  runs.add_observer(&comparator);
  daemon::ApiServer api(context, config.api_endpoint, handler, curve);
  std::optional<daemon::DashboardServer> dashboard;
  if (http) {
    // The dashboard (loopback only) reads: its requests get what a reader key would.
    const auto read_only = [&handler](const v1::Request& request) {
      if (daemon::required_role(request.body_case()) != v1::ROLE_READER) {
        v1::Reply refused;
        *refused.mutable_error() =
            bus::make_error(v1::Error::PERMISSION_DENIED, "the dashboard only reads", "role");
        return refused;
      }
      return handler.handle(request, daemon::Peer{"dashboard", ""});
    };
    dashboard.emplace(*http, read_only, event_log, config.db_path);
  }
  requeue_unfinished_jobs(config.db_path, scheduler);
  daemon::JobFinisher finisher(writer, events);
  finisher.set_stopping([&scheduler] { return scheduler.stopping(); });
  finisher.set_result_observer(
      [&comparator, &calibration](std::uint64_t job_id, const v1::Summary& summary) {
        calibration.fold_in(job_id, summary);
        comparator.on_simulation_result(job_id, summary);
      });
  finisher.set_end_observer(
      [&campaign_progress](std::uint64_t job_id) { campaign_progress.job_ended(job_id); });
  const daemon::ExecutorParts parts{config, scheduler, writer, events, finisher, calibration};
  std::optional<daemon::WorkerPool> workers;
  std::optional<daemon::SlurmExecutor> slurm;
  if (on_slurm) {
    slurm.emplace(parts);
    slurm->start();
  } else {
    workers.emplace(parts);
    workers->start();
  }
  api.start();
  if (curve) {
    spdlog::info("CURVE on: server key {} ({}), {} client keys allowed", config.curve_secret,
                 curve->public_key, allowed_key_count(config.db_path));
  }
  if (dashboard) {
    dashboard->start();
    spdlog::info("dashboard at {}", dashboard->url());
  }
  if (slurm) {
    spdlog::info("meniscusd serving {} (events {}), jobs on Slurm (spool {}), database {}",
                 config.api_endpoint, config.events_endpoint, daemon::spool_folder(config),
                 config.db_path);
  } else {
    spdlog::info("meniscusd serving {} (events {}), {} workers, database {}", config.api_endpoint,
                 config.events_endpoint, config.workers, config.db_path);
  }

  const int signal = shutdown.wait();
  spdlog::info("{}: stopping; no new requests, {} running jobs checkpoint", strsignal(signal),
               scheduler.running_count());
  if (dashboard) dashboard->stop();
  api.stop();
  scheduler.shutdown();
  if (workers) workers->join();
  if (slurm) slurm->join();  // Slurm's jobs run on; the next start follows them again
  calibration.stop();
  events.stop();
  if (zap) zap->stop();
  writer.stop();  // after the workers: their last checkpoints are committed first
  spdlog::info("stopped");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"meniscusd: the Meniscus simulation job service"};
  daemon::DaemonConfig config;
  daemon::add_daemon_options(app, config);
  std::string job_dir;
  bool calibrate = false;
  CLI::App* worker = app.add_subcommand(
      "worker", "run one job from its folder on the spool (what a Slurm batch job runs)");
  worker->add_option("--job-dir", job_dir, "the job's folder")->required();
  worker->add_flag("--calibrate", calibrate,
                   "measure this node's cost calibration into DIR/calibration.json instead");
  CLI11_PARSE(app, argc, argv);

  auto logger = spdlog::stderr_color_mt("meniscusd");
  spdlog::set_default_logger(logger);
  spdlog::set_level(spdlog::level::from_str(config.log_level));
  spdlog::set_pattern("%Y-%m-%dT%H:%M:%S.%e %^%l%$ %v");
  // protobuf reports each unparsable request on stderr by itself; it is a client's mistake,
  // already answered with an Error, so it belongs to the debug log.
  google::protobuf::SetLogHandler(
      [](google::protobuf::LogLevel level, const char* file, int line, const std::string& text) {
        spdlog::log(level >= google::protobuf::LOGLEVEL_FATAL ? spdlog::level::critical
                                                              : spdlog::level::debug,
                    "protobuf {}:{}: {}", file, line, text);
      });

  try {
    if (*worker)
      return calibrate ? daemon::run_calibration_worker(job_dir) : daemon::run_worker(job_dir);
    daemon::ShutdownSignal shutdown;  // before any thread starts
    return serve(config, shutdown);
  } catch (const std::exception& e) {
    spdlog::critical("{}", e.what());
    return 1;
  }
}
