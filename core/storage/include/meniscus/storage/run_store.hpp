#pragma once
// Typed access to experiment runs: the run, its blocks, raw and derived samples (stored exactly
// once per sequence number), and per-block steady states. Writes on the writer thread, reads on a
// connection of their own (as JobStore).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "meniscus/storage/database.hpp"
#include "meniscus/v1/bus.pb.h"

namespace meniscus::storage {

struct NewRun {
  std::string request_id;
  std::string client;
  v1::OpenRun open;
};

struct OpenedRun {
  std::uint64_t run_id = 0;
  bool duplicate = false;
};

// A raw sample with what the daemon derived from it (absent when it could not be derived).
struct IngestedSample {
  v1::RunSample raw;
  std::optional<v1::RunSeriesPoint> derived;
};

struct AppendOutcome {
  std::uint64_t acked_seq = 0;
  std::uint64_t stored = 0;
  std::uint64_t duplicates = 0;
  // The block of sample acked_seq (0 when none is stored): every block before it is complete,
  // even when batches arrive out of order (the file is in order, its seqs without a gap).
  std::uint32_t acked_block = 0;
};

// The derived series of one block (instrument-flagged points left out), for its steady state.
struct BlockSeries {
  std::uint32_t block = 0;
  std::string name;
  std::vector<double> time_s, strain, mu_eff, solid_fraction, inertial_number, reduced_pressure,
      shear_rate_per_s, normal_stress_pa, shear_stress_pa, gap_m, torque_nm;
};

class RunStore {
 public:
  explicit RunStore(Database& db) : db_(db) {}

  // Idempotent by request_id.
  OpenedRun open_run(const NewRun& run);
  // One transaction: blocks (idempotent), samples (duplicates ignored), the run's acked_seq.
  AppendOutcome append(std::uint64_t run_id, const std::vector<v1::RunBlock>& blocks,
                       const std::vector<IngestedSample>& samples);
  void finish_run(std::uint64_t run_id, v1::RunState state, const std::string& message,
                  const std::string& file_sha256);

  std::optional<v1::ExperimentRun> find_run(std::uint64_t run_id);
  std::vector<v1::ExperimentRun> list_runs(std::uint32_t limit);
  std::string sample_json(std::uint64_t run_id);
  std::string cell_json(std::uint64_t run_id);

  // Blocks whose steady state has not been looked for, below `below_block` (all when nullopt).
  std::vector<std::uint32_t> unanalysed_blocks(std::uint64_t run_id,
                                               std::optional<std::uint32_t> below_block);
  // The first and last seq of the block among the acknowledged samples 1..acked_seq (blocks are
  // in seq order, as in the file); first > last when it has none.
  struct SeqRange {
    std::int64_t first = 1;
    std::int64_t last = 0;
  };
  SeqRange block_seq_range(std::uint64_t run_id, std::uint32_t block);
  // Reads the block's acknowledged samples.
  BlockSeries block_series(std::uint64_t run_id, std::uint32_t block);
  // Stores the outcome for the block (a steady state or why there is none); returns the steady
  // state's row id (0 when none). Storing a block twice replaces it.
  std::int64_t store_block_steady_state(const v1::BlockSteadyState& steady);
  std::vector<v1::BlockSteadyState> block_steady_states(std::uint64_t run_id);

  std::vector<v1::RunSeriesPoint> series(std::uint64_t run_id, std::uint32_t max_points,
                                         std::uint64_t& total_points);

 private:
  Database& db_;
};

}  // namespace meniscus::storage
