#pragma once
// The daemon's comparator: on every experiment steady state, compare it with the
// simulations of the same material at that (I, P*), store the comparison and publish it on
// compare/<run_id>; when none covers the state and auto-simulation is on, submit one simulation
// built from the run's sample, and compare when it (or any other simulation) finishes.
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>

#include "daemon_config.hpp"
#include "event_publisher.hpp"
#include "meniscus/storage/database.hpp"
#include "meniscus/storage/writer.hpp"
#include "meniscus/twin/auto_scene.hpp"
#include "meniscus/twin/comparator.hpp"
#include "steady_state_observer.hpp"

namespace meniscus::daemon {

// Tag of the jobs the comparator submits itself.
inline constexpr const char* kAutoSimulationTag = "twin-auto";

twin::MatchTolerances match_tolerances(const DaemonConfig& config);

class TwinComparator : public SteadyStateObserver {
 public:
  // `submit` sends a SubmitJob through the daemon's own request path (validation, limits,
  // scheduling), answering with its Reply.
  using Submit = std::function<v1::Reply(const v1::Request&)>;
  TwinComparator(const DaemonConfig& config, storage::Writer& writer, EventPublisher& events,
                 Submit submit);

  // On the api thread, right after the ingest committed the steady state.
  void on_experiment_steady_state(const v1::BlockSteadyState& steady) override;
  // On a worker thread, after a job's result was stored: records its steady state, then compares
  // the experiment steady states that had no comparison and that it now covers.
  void on_simulation_result(std::uint64_t job_id, const v1::Summary& summary);
  // Steady states of simulations finished before this build ran (no steady_states row yet).
  void backfill_simulation_steady_states();

 private:
  std::optional<v1::Comparison> compare_and_publish(const twin::SteadyPoint& experiment);
  // The priority of an auto-simulation job: cheaper states first (priced by the daemon's own
  // QuoteScene; 0 when it cannot be priced).
  int cheapest_first_priority(const v1::Scene& scene);
  void maybe_auto_simulate(const twin::SteadyPoint& experiment, const v1::BlockSteadyState& steady);
  bool auto_simulation_pending(const twin::SteadyPoint& experiment);

  const DaemonConfig& config_;
  storage::Writer& writer_;
  EventPublisher& events_;
  Submit submit_;
  twin::MatchTolerances tolerances_;
  std::optional<twin::AccuracyPreset> auto_preset_;
  std::mutex mutex_;  // the reader connection and the order of comparisons
  storage::Database reader_;
};

}  // namespace meniscus::daemon
