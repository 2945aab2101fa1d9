#pragma once
// The acquisition side of the daemon: opens runs, derives every sample (physics.md Eq. 4-8),
// commits samples through the writer before acknowledging them, finds each block's steady state
// once the block is complete (the same detection as simulations), stores and publishes it, and
// tells the registered SteadyStateObservers. Socket-free, like RequestHandler.
#include <chrono>
#include <cstdint>
#include <map>
#include <vector>

#include "access_rules.hpp"
#include "block_series_cache.hpp"
#include "event_publisher.hpp"
#include "meniscus/rheology/rheometer_reading.hpp"
#include "meniscus/storage/database.hpp"
#include "meniscus/storage/writer.hpp"
#include "meniscus/v1/bus.pb.h"
#include "refusal.hpp"
#include "steady_state_observer.hpp"

namespace meniscus::daemon {

class RunIngest {
 public:
  RunIngest(const std::string& db_path, storage::Writer& writer, EventPublisher* events);

  // Observers are not owned; register them before the api starts.
  void add_observer(SteadyStateObserver* observer) { observers_.push_back(observer); }

  v1::OpenRunReply open_run(const v1::OpenRun& open, const std::string& request_id,
                            const std::string& client);
  // Only the run's owner (or an admin) may add to or finish a run.
  v1::Ack append(const v1::AppendSamples& append, const Caller& caller);
  v1::FinishRunReply finish_run(const v1::FinishRun& finish, const Caller& caller);
  v1::ListRunsReply list_runs(const v1::ListRuns& list);
  v1::GetRunSteadyReply get_run_steady(const v1::GetRunSteady& get);
  v1::GetRunSeriesReply get_run_series(const v1::GetRunSeries& get);

 private:
  struct RunContext {
    rheology::AnnularCell cell;
    rheology::GranularSample sample;
    bool acquiring = true;
    std::string owner;  // the client that opened it
    std::chrono::steady_clock::time_point last_sample_event{};
    BlockSeriesCache blocks;  // committed, not yet analysed
  };
  RunContext& context(std::uint64_t run_id);
  v1::ExperimentRun require_run(std::uint64_t run_id);
  // Analyses the blocks below `below_block` (all when nullopt) that have not been analysed.
  std::vector<v1::BlockSteadyState> analyse_blocks(std::uint64_t run_id,
                                                   std::optional<std::uint32_t> below_block);

  storage::Writer& writer_;
  EventPublisher* events_;
  storage::Database reader_;
  std::map<std::uint64_t, RunContext> runs_;
  std::vector<SteadyStateObserver*> observers_;
};

}  // namespace meniscus::daemon
