#include "acquire_support.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "meniscus/experiment/lab_files.hpp"
#include "meniscus/proto/json.hpp"
#include "meniscus/storage/database.hpp"

namespace meniscus::testing {
namespace {

const std::string kExamples = MENISCUS_EXAMPLES_DIR;

}  // namespace

std::string example_log() {
  return kExamples + "/rheometer/annular-ps500-eps0.03.csv";
}
std::string example_cell() {
  return kExamples + "/cells/navier-annular.json";
}
std::string example_sample() {
  return kExamples + "/samples/ps500-silicone-eps0.03.json";
}

google::protobuf::Struct parse_json(const std::string& json) {
  google::protobuf::Struct tree;
  EXPECT_TRUE(proto::from_json(json, tree, proto::UnknownFields::kRejected).ok()) << json;
  return tree;
}

double number(const google::protobuf::Struct& s, const std::string& key) {
  return s.fields().at(key).number_value();
}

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

void expect_matches_truth(const v1::SteadyState& steady, const google::protobuf::Struct& truth) {
  expect_matches_truth(steady.mu_eff(), steady.solid_fraction(), steady.inertial_number(),
                       steady.reduced_pressure(), truth);
}

void expect_blocks_match_truth(const v1::GetRunSteadyReply& steady) {
  const auto truth = truth_steps();
  ASSERT_EQ(steady.blocks_size(), static_cast<int>(truth.size()));
  for (int b = 0; b < steady.blocks_size(); ++b) {
    SCOPED_TRACE(b);
    ASSERT_TRUE(steady.blocks(b).has_steady()) << steady.blocks(b).note();
    expect_matches_truth(steady.blocks(b).steady(), truth[b]);
  }
}

CommandResult acquire(const Daemon& daemon, const std::filesystem::path& file,
                      const std::vector<std::string>& extra) {
  std::vector<std::string> args = {
      "acquire",        file.string(), "--cell",     example_cell(), "--sample",
      example_sample(), "--api",       daemon.api(), "--outbox",     file.string() + ".outbox"};
  args.insert(args.end(), extra.begin(), extra.end());
  return run_cli(args);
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

void write_file(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

}  // namespace meniscus::testing
