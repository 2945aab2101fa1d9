#include "request_queue.hpp"

#include <utility>

namespace meniscus::daemon {
namespace {

// An undecodable request is answered with its error in arrival order, among the others.
bool is_acquisition(const ReceivedRequest& received) {
  return received.routed.request &&
         required_role(received.routed.request->body_case()) == v1::ROLE_ACQUISITION;
}

}  // namespace

void RequestQueue::push(ReceivedRequest request) {
  bytes_ += request.bytes;
  (is_acquisition(request) ? acquisition_ : others_).push_back(std::move(request));
}

std::optional<ReceivedRequest> RequestQueue::pop() {
  std::deque<ReceivedRequest>& from = acquisition_.empty() ? others_ : acquisition_;
  if (from.empty()) return std::nullopt;
  ReceivedRequest next = std::move(from.front());
  from.pop_front();
  bytes_ -= next.bytes;
  return next;
}

}  // namespace meniscus::daemon
