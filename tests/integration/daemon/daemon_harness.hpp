#pragma once
// The real meniscusd binary on loopback for integration tests: free ports, a temporary database,
// start, stop (SIGTERM), kill -9; plus the tiny scene and a way to run the CLI.
#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "meniscus/bus/client.hpp"
#include "meniscus/proto/json.hpp"
#include "meniscus/runner/runner.hpp"
#include "meniscus/v1/accuracy.pb.h"
#include "meniscus/v1/scene.pb.h"

namespace meniscus::testing {

// A fresh directory, removed with everything in it.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// A TCP port on 127.0.0.1 that nothing listened on a moment ago.
int free_port();

class Daemon {
 public:
  // Picks free ports; the database lives in `dir`. The daemon runs with --calibrate off unless
  // `extra_args` say --calibrate on.
  explicit Daemon(const std::filesystem::path& dir, std::vector<std::string> extra_args = {});
  ~Daemon();  // kills the process if it still runs
  Daemon(const Daemon&) = delete;
  Daemon& operator=(const Daemon&) = delete;

  // Starts the binary and waits until it answers a Ping.
  void start();
  // SIGTERM, then waits; returns the exit code (-1 when it died of a signal or did not exit).
  int terminate(std::chrono::seconds patience = std::chrono::seconds(30));
  // SIGKILL, then reaps it.
  void kill_hard();
  bool running();
  pid_t pid() const { return pid_; }

  std::string api() const { return "tcp://127.0.0.1:" + std::to_string(api_port_); }
  std::string events() const { return "tcp://127.0.0.1:" + std::to_string(events_port_); }
  std::filesystem::path db_path() const { return dir_ / "meniscus.db"; }
  std::filesystem::path log_path() const { return dir_ / "meniscusd.log"; }
  std::string log() const;

  // With CURVE (--curve-secret in the extra args): the keys every client_options() carries,
  // start()'s ping included. Set before start().
  void use_keys(bus::CurveClientKeys keys) { keys_ = std::move(keys); }
  bus::ClientOptions client_options(const std::string& client_name = "tester") const;

 private:
  std::filesystem::path dir_;
  std::vector<std::string> extra_args_;
  int api_port_;
  int events_port_;
  pid_t pid_ = -1;
  std::optional<bus::CurveClientKeys> keys_;
};

// What most tests begin with: meniscusd started on a fresh directory, and a client of it. A test
// names the parts with `auto& [dir, daemon, client] = started;`.
struct StartedDaemon {
  explicit StartedDaemon(std::vector<std::string> extra_args = {});
  TempDir dir;
  Daemon daemon;
  bus::Client client;
};

// The tiny dry scene of data/tiny-dry.json (a few seconds of work), optionally with more strain.
v1::Scene tiny_scene(std::optional<double> strain = std::nullopt);
std::string tiny_scene_path();
// A scene of examples/scenes/ ("dry-accuracy.json").
v1::Scene example_scene(const std::string& file_name);
// dry-accuracy.json with a loose target (mu_eff within 0.03): the shipped model picks a sub-second
// configuration.
v1::Scene loosely_targeted_scene();
// Writes `scene` as protobuf JSON (what `meniscus submit` reads) to `path`; returns the path.
std::string write_scene(const std::filesystem::path& path, const v1::Scene& scene);

// The whole file as bytes; empty when it cannot be read (the test's expectation then fails).
std::string read_text(const std::filesystem::path& path);

// A CLI's --json output read back into its message; a parse failure fails the test.
template <typename Message>
Message parse(const std::string& json) {
  Message message;
  EXPECT_TRUE(proto::from_json(json, message, proto::UnknownFields::kRejected).ok()) << json;
  return message;
}

// What run_scene gives locally for `scene` with one thread (as the daemon's workers run it).
runner::RunResult run_locally(const v1::Scene& scene);

// The summary without the fields that measure the machine rather than the physics.
v1::Summary without_timings(v1::Summary summary);

// The flags of a daemon that checkpoints its running job every 0.2 s.
std::vector<std::string> frequent_checkpoint_flags();
// Starts a daemon on `dir` with `flags`, submits `scene` and kills the daemon (SIGKILL) once the
// job has a checkpoint past strain 0.2. Returns the job's id; 0 (and a test failure) when the job
// ended first or had no checkpoint before its end.
std::uint64_t kill_after_a_checkpoint(const std::filesystem::path& dir, const v1::Scene& scene,
                                      const std::vector<std::string>& flags);

// Polls GetJob until `done(job)` or the timeout; returns the last job seen.
v1::Job wait_for_job(bus::Client& client, std::uint64_t job_id,
                     const std::function<bool(const v1::Job&)>& done,
                     std::chrono::milliseconds timeout = std::chrono::seconds(60));
bool is_final(const v1::Job& job);

// Polls the daemon's database (a connection of its own) until the cost calibration stored for
// `machine` satisfies `ready`; nullopt at the timeout.
std::optional<v1::CostCalibration> wait_for_calibration(
    const std::filesystem::path& db_path, const std::string& machine,
    const std::function<bool(const v1::CostCalibration&)>& ready, std::chrono::seconds timeout);

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};
// Runs the meniscus CLI with these arguments.
CommandResult run_cli(const std::vector<std::string>& args);
// Runs meniscusd with these arguments to its end (for one that must refuse to start).
CommandResult run_daemon_to_exit(const std::vector<std::string>& args);

}  // namespace meniscus::testing
