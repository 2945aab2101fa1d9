// The daemon's own limits (issue "Safe to put on the lab network"): where it may listen, one
// daemon per database, ids no row can have, limits that cannot be negative, text from requests
// in its log, and a client that floods it without reading.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <thread>
#include <zmq_addon.hpp>

#include "daemon_harness.hpp"
#include "meniscus/bus/framing.hpp"
#include "meniscus/storage/database.hpp"

namespace meniscus::testing {
namespace {

using namespace std::chrono_literals;

constexpr std::uint64_t kLargestId = 18446744073709551615ull;  // 2^64 - 1

long resident_kib(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  }
  return -1;
}

TEST(DaemonLimits, ANonLoopbackAddressWithoutCurveIsRefusedAtStart) {
  TempDir dir;
  const CommandResult refused =
      run_daemon_to_exit({"--db", (dir.path() / "m.db").string(), "--api",
                          "tcp://0.0.0.0:" + std::to_string(free_port()), "--calibrate", "off"});
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.err.find("without authentication"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("--curve-secret"), std::string::npos) << refused.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "m.db"));  // refused before anything
}

TEST(DaemonLimits, ASecondDaemonOnTheSameDatabaseIsRefusedWithTheFirstOnesPid) {
  StartedDaemon started;
  auto& [dir, daemon, client] = started;
  const CommandResult second = run_daemon_to_exit(
      {"--db", daemon.db_path().string(), "--api", "tcp://127.0.0.1:" + std::to_string(free_port()),
       "--events", "tcp://127.0.0.1:" + std::to_string(free_port()), "--calibrate", "off"});
  EXPECT_EQ(second.exit_code, 1);
  EXPECT_NE(second.err.find("in use by another meniscusd"), std::string::npos) << second.err;
  EXPECT_NE(second.err.find("pid " + std::to_string(daemon.pid())), std::string::npos)
      << second.err;
  EXPECT_NE(second.err.find(daemon.api()), std::string::npos) << second.err;
  EXPECT_NO_THROW(client.ping());  // the first one serves on
  EXPECT_EQ(daemon.terminate(), 0);
  // Once it has stopped, the database is free again.
  Daemon next(dir.path());
  EXPECT_NO_THROW(next.start());
  EXPECT_EQ(next.terminate(), 0);
}

TEST(DaemonLimits, IdsThatNoRowCanHaveAreNotFound) {
  StartedDaemon started;
  auto& [dir, daemon, client] = started;
  std::vector<v1::Request> requests(5);
  requests[0].mutable_get_job()->set_job_id(kLargestId);
  requests[1].mutable_get_result()->set_job_id(kLargestId);
  requests[2].mutable_get_run_steady()->set_run_id(kLargestId);
  requests[3].mutable_get_campaign()->set_campaign_id(kLargestId);
  requests[4].mutable_list_comparisons()->set_run_id(kLargestId);
  for (const auto& request : requests) {
    const v1::Reply reply = client.call(request);
    ASSERT_TRUE(reply.has_error()) << request.DebugString();
    EXPECT_EQ(reply.error().code(), v1::Error::NOT_FOUND) << reply.error().message();
    EXPECT_NE(reply.error().message().find("18446744073709551615"), std::string::npos);
  }
  EXPECT_EQ(daemon.terminate(), 0);
}

TEST(DaemonLimits, NegativeOrZeroLimitsAreRefusedAtStart) {
  TempDir dir;
  for (const auto& [option, value] :
       {std::pair{"--max-steps", "-5"}, std::pair{"--max-steps", "0"},
        std::pair{"--max-particles", "-1"}, std::pair{"--max-queued-per-client", "0"}}) {
    const CommandResult refused = run_daemon_to_exit(
        {"--db", (dir.path() / "m.db").string(), option, value, "--calibrate", "off"});
    EXPECT_NE(refused.exit_code, 0) << option << " " << value;
    EXPECT_NE(refused.err.find(option), std::string::npos) << refused.err;
  }
}

TEST(DaemonLimits, TextFromRequestsNeverForgesOrFloodsTheLog) {
  StartedDaemon started;
  auto& [dir, daemon, client] = started;
  const std::string forged =
      "x\n2026-12-17T00:00:00.000 critical forged line\x1b[2J\x1b]0;pwned\x07";
  for (const std::string& request_id : {forged, std::string(1 << 20, 'a')}) {
    v1::Request request;
    request.set_request_id(request_id);
    request.mutable_get_job()->set_job_id(1);
    const v1::Reply reply = client.call(request);
    ASSERT_TRUE(reply.has_error());
    EXPECT_EQ(reply.error().code(), v1::Error::INVALID_ARGUMENT);
    EXPECT_EQ(reply.error().field(), "request_id");
    EXPECT_LT(reply.error().message().size(), 200u);
  }
  // An error that quotes a field's value quotes it without its control bytes.
  v1::Request steady;
  steady.mutable_list_steady_states()->set_source("sim\x1b[31mulation");
  const v1::Reply quoted = client.call(steady);
  ASSERT_TRUE(quoted.has_error());
  EXPECT_EQ(quoted.error().message().find('\x1b'), std::string::npos);
  EXPECT_NE(quoted.error().message().find("\\x1b"), std::string::npos) << quoted.error().message();
  // A scene whose name carries escape codes: refused or run, it is never printed raw.
  v1::Request named;
  named.set_request_id("escape-name");
  *named.mutable_submit_job()->mutable_scene() = tiny_scene();
  named.mutable_submit_job()->set_name("job\x1b[31m red");
  EXPECT_TRUE(client.call(named).has_error());
  EXPECT_EQ(daemon.terminate(), 0);
  const std::string log = daemon.log();
  EXPECT_EQ(log.find('\x1b'), std::string::npos);
  EXPECT_EQ(log.find("forged line"), std::string::npos);
  std::istringstream lines(log);
  std::string line;
  while (std::getline(lines, line)) EXPECT_LT(line.size(), 4096u);
}

TEST(DaemonLimits, AClientThatSendsWithoutReadingCostsBoundedMemory) {
  StartedDaemon started;
  auto& [dir, daemon, client] = started;
  const long before = resident_kib(daemon.pid());
  ASSERT_GT(before, 0);

  zmq::context_t context(1);
  zmq::socket_t flood(context, zmq::socket_type::dealer);
  flood.set(zmq::sockopt::linger, 0);
  flood.set(zmq::sockopt::sndhwm, 16);
  flood.connect(daemon.api());
  v1::Request request;
  request.set_request_id("flood");
  request.mutable_submit_job()->add_tags(std::string(8 << 20, 't'));  // 8 MiB, refused
  const std::string bytes = request.SerializeAsString();
  int sent = 0;
  const auto deadline = std::chrono::steady_clock::now() + 6s;
  while (std::chrono::steady_clock::now() < deadline && sent < 400) {
    if (flood.send(zmq::buffer(bytes), zmq::send_flags::dontwait)) {
      ++sent;
    } else {
      std::this_thread::sleep_for(5ms);  // held back: the daemon reads no further ahead
    }
  }
  std::this_thread::sleep_for(1s);
  const long after = resident_kib(daemon.pid());
  EXPECT_GT(sent, 16);
  // At most 8 requests of 8 MiB read ahead and 100 small replies: far below 300 MiB.
  EXPECT_LT(after - before, 300 * 1024)
      << sent << " requests sent, " << before << " -> " << after << " KiB";
  bus::ClientOptions options = daemon.client_options("other");
  options.timeout = 2s;
  bus::Client other(options);
  EXPECT_NO_THROW(other.ping());  // the others are still served
  flood.close();
  EXPECT_EQ(daemon.terminate(), 0);
}

TEST(DaemonLimits, ACorruptDatabaseFileIsNamed) {
  TempDir dir;
  const auto garbage = dir.path() / "garbage.db";
  std::ofstream(garbage, std::ios::binary) << std::string(8192, '\x5a');
  const CommandResult refused =
      run_daemon_to_exit({"--db", garbage.string(), "--calibrate", "off"});
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.err.find(garbage.string()), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("not a database"), std::string::npos) << refused.err;
}

TEST(DaemonLimits, ACorruptCheckpointIsNamedAndTheJobStartsAgainFromTheBeginning) {
  TempDir dir;
  const v1::Scene scene = tiny_scene(3.0);
  const std::vector<std::string> flags = frequent_checkpoint_flags();
  const std::uint64_t job_id = kill_after_a_checkpoint(dir.path(), scene, flags);
  ASSERT_NE(job_id, 0u);
  {  // 100 bytes in the middle of the stored checkpoint overwritten
    storage::Database db = storage::Database::open((dir.path() / "meniscus.db").string());
    auto read = db.prepare("SELECT checkpoint FROM jobs WHERE job_id = ?");
    read.bind(1, job_id);
    ASSERT_TRUE(read.step());
    std::string bytes = read.column_blob(0);
    ASSERT_GT(bytes.size(), 400u);
    std::fill_n(bytes.begin() + static_cast<long>(bytes.size() / 2), 100, '\x55');
    db.prepare("UPDATE jobs SET checkpoint = ?2 WHERE job_id = ?1")
        .bind_all(job_id, storage::Blob{bytes})
        .run();
  }
  Daemon daemon(dir.path(), flags);
  daemon.start();
  bus::Client client(daemon.client_options());
  const v1::Job job = wait_for_job(client, job_id, is_final);
  ASSERT_EQ(job.state(), v1::JOB_STATE_DONE) << job.message() << "\n" << daemon.log();
  const v1::Summary stored = client.get_result(job_id).summary();
  EXPECT_EQ(daemon.terminate(), 0);
  const std::string log = daemon.log();
  EXPECT_NE(log.find("checkpoint (stored in " + daemon.db_path().string()), std::string::npos)
      << log;
  EXPECT_NE(log.find("starting again from the beginning"), std::string::npos) << log;
  // From the beginning, the result is the one of an uninterrupted run.
  EXPECT_EQ(stored.mu_eff(), run_locally(scene).summary.mu_eff());
}

}  // namespace
}  // namespace meniscus::testing
