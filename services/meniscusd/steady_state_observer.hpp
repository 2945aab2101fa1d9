#pragma once
// The hook for whatever reacts to a newly stored experiment steady state (the twin's comparator
// registers here). Called on the api thread right after the steady state is committed.
#include "meniscus/v1/bus.pb.h"

namespace meniscus::daemon {

class SteadyStateObserver {
 public:
  virtual ~SteadyStateObserver() = default;
  // `steady` holds the run, the block and the stored row id (steady_states.steady_state_id).
  // Must not throw; exceptions are logged and dropped.
  virtual void on_experiment_steady_state(const v1::BlockSteadyState& steady) = 0;
};

}  // namespace meniscus::daemon
