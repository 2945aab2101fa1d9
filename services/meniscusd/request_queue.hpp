#pragma once
// The api's requests received but not yet served, in the order they will be served: acquisition
// requests (OpenRun, AppendSamples, FinishRun) before every other, first come first served
// within each kind. A rheometer streams at the instrument's pace and its client holds a batch in
// flight until the reply, so a batch that waited behind a hundred dashboard queries would slow
// the ingest by their whole cost; a query waits instead, which nobody watching notices.
#include <cstddef>
#include <deque>
#include <optional>

#include "access_rules.hpp"
#include "meniscus/bus/framing.hpp"

namespace meniscus::daemon {

struct ReceivedRequest {
  bus::RoutedRequest routed;
  Peer peer;
  std::size_t bytes = 0;  // the frames' size, for the queue's bound
};

class RequestQueue {
 public:
  // Full at `max_requests` requests or `max_bytes` bytes, whichever comes first: the api then
  // stops reading, and libzmq's per-connection limits hold the senders back.
  RequestQueue(std::size_t max_requests, std::size_t max_bytes)
      : max_requests_(max_requests), max_bytes_(max_bytes) {}

  void push(ReceivedRequest request);
  // The next request to serve, or nothing when the queue is empty.
  std::optional<ReceivedRequest> pop();

  bool full() const { return size() >= max_requests_ || bytes_ >= max_bytes_; }
  bool empty() const { return size() == 0; }
  std::size_t size() const { return acquisition_.size() + others_.size(); }

 private:
  std::size_t max_requests_;
  std::size_t max_bytes_;
  std::size_t bytes_ = 0;
  std::deque<ReceivedRequest> acquisition_;
  std::deque<ReceivedRequest> others_;
};

}  // namespace meniscus::daemon
