#pragma once
// What the acquisition integration tests share: the example files and their truth, `meniscus
// acquire` into a daemon, and what the daemon then holds (steady states, row counts).
#include <google/protobuf/struct.pb.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "daemon_harness.hpp"

namespace meniscus::testing {

// examples/: the synthetic annular log, its truth, the cell and the sample.
std::string example_log();
std::string example_cell();
std::string example_sample();

google::protobuf::Struct parse_json(const std::string& json);
double number(const google::protobuf::Struct& s, const std::string& key);

// The truth's steps, in order.
std::vector<google::protobuf::Struct> truth_steps();

// Within the tolerances: mu_eff 0.01, phi 0.003, I 3 %, P* 1 %.
void expect_matches_truth(double mu, double phi, double inertial, double pstar,
                          const google::protobuf::Struct& truth);
void expect_matches_truth(const v1::SteadyState& steady, const google::protobuf::Struct& truth);
// A run of the example log: one block per truth step, each with its steady state matching.
void expect_blocks_match_truth(const v1::GetRunSteadyReply& steady);

// `meniscus acquire FILE --cell --sample --api --outbox` (outbox beside the file) plus `extra`.
CommandResult acquire(const Daemon& daemon, const std::filesystem::path& file,
                      const std::vector<std::string>& extra = {});

v1::GetRunSteadyReply run_steady(bus::Client& client, std::uint64_t run_id);

// The first column of the first row of `sql` on the daemon's database (read-only).
std::int64_t count(const std::filesystem::path& db, const std::string& sql);

void write_file(const std::filesystem::path& path, const std::string& bytes);

}  // namespace meniscus::testing
