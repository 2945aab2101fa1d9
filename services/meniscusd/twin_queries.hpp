#pragma once
// The twin's queries for dashboards: comparisons and steady states (filtered by source, I range,
// P* range, liquid content, material). Served on the api thread with a connection of its own.
#include <string>

#include "meniscus/storage/database.hpp"
#include "meniscus/v1/bus.pb.h"

namespace meniscus::daemon {

class TwinQueries {
 public:
  explicit TwinQueries(const std::string& db_path);
  // False when the request is not one of these. Throws Refusal for a bad filter.
  bool handle(const v1::Request& request, v1::Reply& reply);

 private:
  v1::ListComparisonsReply list_comparisons(const v1::ListComparisons& list);
  v1::ListSteadyStatesReply list_steady_states(const v1::ListSteadyStates& list);

  storage::Database reader_;
};

}  // namespace meniscus::daemon
