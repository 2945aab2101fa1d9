// The synthetic annular log through `inspect` and through a daemon run, against its truth;
// kill -9 of the daemon during an acquisition; bad inputs that store nothing.
#include <google/protobuf/struct.pb.h>
#include <google/protobuf/util/json_util.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <thread>

#include "daemon_harness.hpp"
#include "meniscus/experiment/lab_files.hpp"
#include "meniscus/experiment/sha256.hpp"
#include "meniscus/storage/database.hpp"

namespace meniscus::testing {
namespace {

const std::string kExamples = MENISCUS_EXAMPLES_DIR;
const std::string kLog = kExamples + "/rheometer/annular-ps500-eps0.03.csv";
const std::string kCell = kExamples + "/cells/navier-annular.json";
const std::string kSample = kExamples + "/samples/ps500-silicone-eps0.03.json";

google::protobuf::Struct parse_json(const std::string& json) {
  google::protobuf::Struct tree;
  EXPECT_TRUE(google::protobuf::util::JsonStringToMessage(json, &tree).ok()) << json;
  return tree;
}

double number(const google::protobuf::Struct& s, const std::string& key) {
  return s.fields().at(key).number_value();
}

// The truth's steps, in order.
std::vector<google::protobuf::Struct> truth_steps() {
  const auto truth = parse_json(
      experiment::read_file_bytes(kExamples + "/rheometer/annular-ps500-eps0.03.truth.json"));
  std::vector<google::protobuf::Struct> steps;
  for (const auto& step : truth.fields().at("steps").list_value().values()) {
    steps.push_back(step.struct_value());
  }
  return steps;
}

void expect_matches_truth(double mu, double phi, double inertial, double pstar,
                          const google::protobuf::Struct& truth) {
  EXPECT_NEAR(mu, number(truth, "mu_eff"), 0.01);
  EXPECT_NEAR(phi, number(truth, "solid_fraction"), 0.003);
  EXPECT_NEAR(inertial, number(truth, "inertial_number"), 0.03 * number(truth, "inertial_number"));
  EXPECT_NEAR(pstar, number(truth, "reduced_pressure"), 0.01 * number(truth, "reduced_pressure"));
}

TEST(AcquisitionIntegration, InspectGivesEachIntervalsSteadyStateOfTheTruth) {
  const auto result = run_cli({"inspect", kLog, "--cell", kCell, "--sample", kSample, "--json"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto report = parse_json(result.out);
  EXPECT_EQ(report.fields().at("format").string_value(), "rheocompass");
  EXPECT_EQ(report.fields().at("encoding").string_value(), "utf-16le");
  const auto& blocks = report.fields().at("blocks").list_value();
  const auto truth = truth_steps();
  ASSERT_EQ(blocks.values_size(), static_cast<int>(truth.size()));
  for (int b = 0; b < blocks.values_size(); ++b) {
    SCOPED_TRACE(b);
    const auto& block = blocks.values(b).struct_value();
    for (const char* key : {"name", "columns", "units", "points", "invalid_points", "steady"}) {
      EXPECT_TRUE(block.fields().contains(key)) << key;
    }
    const auto& steady = block.fields().at("steady").struct_value();
    expect_matches_truth(number(steady, "mu_eff"), number(steady, "solid_fraction"),
                         number(steady, "inertial_number"), number(steady, "reduced_pressure"),
                         truth[b]);
  }
}

TEST(AcquisitionIntegration, InspectWithoutCellGivesNullSteadyStates) {
  const auto result = run_cli({"inspect", kLog, "--json"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto report = parse_json(result.out);
  const auto& block = report.fields().at("blocks").list_value().values(0).struct_value();
  EXPECT_EQ(block.fields().at("steady").kind_case(), google::protobuf::Value::kNullValue);
  EXPECT_EQ(number(block, "points"), 283);
}

v1::GetRunSteadyReply run_steady(bus::Client& client, std::uint64_t run_id) {
  v1::Request request;
  request.mutable_get_run_steady()->set_run_id(run_id);
  const v1::Reply reply = client.call(request);
  EXPECT_FALSE(reply.has_error()) << reply.error().message();
  return reply.get_run_steady();
}

std::int64_t count(const std::filesystem::path& db, const std::string& sql) {
  auto reader = storage::Database::open(db.string(), {.read_only = true});
  auto statement = reader.prepare(sql);
  statement.step();
  return statement.column_int(0);
}

TEST(AcquisitionIntegration, DaemonRunStoresTheTruthsSteadyStates) {
  TempDir dir;
  Daemon daemon(dir.path());
  daemon.start();
  const auto result =
      run_cli({"acquire", kLog, "--cell", kCell, "--sample", kSample, "--api", daemon.api(),
               "--outbox", (dir.path() / "outbox").string(), "--operator", "tester"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const std::uint64_t run_id = std::stoull(result.out);
  EXPECT_EQ(result.out, std::to_string(run_id) + "\n");  // the id alone

  bus::Client client(daemon.client_options());
  const auto steady = run_steady(client, run_id);
  EXPECT_EQ(steady.run().state(), v1::RUN_STATE_FINISHED);
  EXPECT_EQ(steady.run().points(), 1003u);
  EXPECT_EQ(steady.run().file_sha256(), experiment::sha256_hex(experiment::read_file_bytes(kLog)));
  EXPECT_EQ(steady.run().operator_name(), "tester");
  const auto truth = truth_steps();
  ASSERT_EQ(steady.blocks_size(), static_cast<int>(truth.size()));
  for (int b = 0; b < steady.blocks_size(); ++b) {
    SCOPED_TRACE(b);
    ASSERT_TRUE(steady.blocks(b).has_steady()) << steady.blocks(b).note();
    const auto& s = steady.blocks(b).steady();
    expect_matches_truth(s.mu_eff(), s.solid_fraction(), s.inertial_number(), s.reduced_pressure(),
                         truth[b]);
    EXPECT_GT(s.mu_eff_std(), s.mu_eff_err());  // lab's std and the standard error both kept
  }
  EXPECT_EQ(count(daemon.db_path(), "SELECT COUNT(*) FROM derived_samples"), 1003);
  EXPECT_EQ(
      count(daemon.db_path(), "SELECT COUNT(*) FROM steady_states WHERE source = 'experiment'"), 7);
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "outbox"));

  const auto listed = run_cli({"runs", "--json", "--api", daemon.api()});
  ASSERT_EQ(listed.exit_code, 0) << listed.err;
  EXPECT_NE(listed.out.find("\"points\": 1003"), std::string::npos) << listed.out;
  const auto shown = run_cli({"steady", std::to_string(run_id), "--json", "--api", daemon.api()});
  ASSERT_EQ(shown.exit_code, 0) << shown.err;
  EXPECT_NE(shown.out.find("mu_eff_err"), std::string::npos);
}

TEST(AcquisitionIntegration, KilledDaemonLosesAndDuplicatesNothing) {
  TempDir dir;
  Daemon daemon(dir.path());
  daemon.start();
  // About 500 s of log at 250x: two seconds of acquisition, small batches so that many are in
  // flight when the daemon dies.
  CommandResult result;
  std::thread acquire([&] {
    result = run_cli({"acquire", kLog, "--cell", kCell, "--sample", kSample, "--api", daemon.api(),
                      "--outbox", (dir.path() / "outbox").string(), "--speed", "250", "--timeout",
                      "0.5", "--retry-for", "60"});
  });
  // Kill only once samples are arriving (a loaded machine may take long to start the client),
  // and stay down longer than the bus client's 3 attempts of --timeout, so that the request in
  // flight must fail and be resent by acquire's own retry loop.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  std::int64_t stored = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (std::filesystem::exists(daemon.db_path())) {
      try {
        stored = count(daemon.db_path(), "SELECT COUNT(*) FROM raw_samples");
      } catch (const std::exception&) {
        stored = 0;  // the schema may not be there yet
      }
    }
    if (stored >= 20) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  daemon.kill_hard();
  ASSERT_GE(stored, 20) << "no samples arrived within 30 s";
  ASSERT_LT(stored, 1003) << "the acquisition ended before the kill";
  std::this_thread::sleep_for(std::chrono::milliseconds(2000));
  daemon.start();
  acquire.join();
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.err.find("retrying"), std::string::npos)
      << "the kill missed the acquisition; stderr: " << result.err;
  EXPECT_EQ(count(daemon.db_path(), "SELECT COUNT(*) FROM raw_samples"), 1003);
  EXPECT_EQ(count(daemon.db_path(), "SELECT COUNT(DISTINCT seq) FROM raw_samples"), 1003);
  EXPECT_EQ(count(daemon.db_path(), "SELECT MAX(seq) FROM raw_samples"), 1003);
  EXPECT_EQ(
      count(daemon.db_path(), "SELECT COUNT(*) FROM experiment_runs WHERE status = 'finished'"), 1);
}

void write(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

TEST(AcquisitionIntegration, BadFilesStoreNothingAndTheDaemonGoesOn) {
  TempDir dir;
  Daemon daemon(dir.path());
  daemon.start();
  const std::string log = experiment::read_file_bytes(kLog);
  struct Bad {
    std::string name;
    std::string bytes;
  };
  std::string garbage(4096, '\0');
  for (std::size_t i = 0; i < garbage.size(); ++i) garbage[i] = static_cast<char>((i * 7919) % 256);
  const std::string no_gap =
      "Action Name;Time (action)(s);Torque(N m);Normal force(N);Angular displacement(rad)\n"
      "step 1;0.5;0.01;2.9;0.1\nstep 1;1.0;0.01;2.9;0.2\n";
  const std::string unknown_unit =
      "Action Name;Time (action)(s);Torque(furlong m);Normal force(N);Gap(mm);"
      "Angular displacement(rad)\nstep 1;0.5;0.01;2.9;9.8;0.1\n";
  const std::vector<Bad> bad = {{"truncated.csv", log.substr(0, log.size() / 2 + 1)},
                                {"garbage.csv", garbage},
                                {"no-gap.csv", no_gap},
                                {"unknown-unit.csv", unknown_unit}};
  for (const auto& [name, bytes] : bad) {
    SCOPED_TRACE(name);
    write(dir.path() / name, bytes);
    const auto result =
        run_cli({"acquire", (dir.path() / name).string(), "--cell", kCell, "--sample", kSample,
                 "--api", daemon.api(), "--outbox", (dir.path() / (name + ".outbox")).string()});
    EXPECT_EQ(result.exit_code, 2) << result.out << result.err;
    EXPECT_NE(result.err.find(name), std::string::npos) << result.err;  // names the file
    EXPECT_TRUE(result.out.empty());
  }
  EXPECT_EQ(count(daemon.db_path(), "SELECT COUNT(*) FROM experiment_runs"), 0);
  EXPECT_EQ(count(daemon.db_path(), "SELECT COUNT(*) FROM raw_samples"), 0);
  bus::Client client(daemon.client_options());
  EXPECT_NO_THROW(client.ping());
}

}  // namespace
}  // namespace meniscus::testing
