// The api's serving order: acquisition requests first, first come first served within each kind,
// and a bound in count and bytes.
#include "request_queue.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace meniscus::daemon {
namespace {

ReceivedRequest received(const std::string& id, v1::Request::BodyCase body,
                         std::size_t bytes = 10) {
  ReceivedRequest r;
  r.bytes = bytes;
  v1::Request request;
  request.set_request_id(id);
  switch (body) {
    case v1::Request::kAppendSamples:
      request.mutable_append_samples();
      break;
    case v1::Request::kOpenRun:
      request.mutable_open_run();
      break;
    case v1::Request::kListJobs:
      request.mutable_list_jobs();
      break;
    case v1::Request::kPing:
      request.mutable_ping();
      break;
    default:
      break;
  }
  if (body != v1::Request::BODY_NOT_SET) r.routed.request = request;
  r.routed.request_id = id;
  return r;
}

std::vector<std::string> served_order(RequestQueue& queue) {
  std::vector<std::string> ids;
  while (auto next = queue.pop()) ids.push_back(next->routed.request_id);
  return ids;
}

TEST(RequestQueue, AcquisitionGoesFirstAndEachKindKeepsItsOrder) {
  RequestQueue queue(100, 1000);
  queue.push(received("q1", v1::Request::kListJobs));
  queue.push(received("a1", v1::Request::kOpenRun));
  queue.push(received("q2", v1::Request::kPing));
  queue.push(received("bad", v1::Request::BODY_NOT_SET));  // undecodable: among the others
  queue.push(received("a2", v1::Request::kAppendSamples));
  EXPECT_EQ(queue.size(), 5u);
  EXPECT_EQ(served_order(queue), (std::vector<std::string>{"a1", "a2", "q1", "q2", "bad"}));
  EXPECT_TRUE(queue.empty());
  EXPECT_FALSE(queue.pop());
}

TEST(RequestQueue, FullAtItsCountOrItsBytes) {
  RequestQueue by_count(2, 1000);
  by_count.push(received("1", v1::Request::kPing));
  EXPECT_FALSE(by_count.full());
  by_count.push(received("2", v1::Request::kPing));
  EXPECT_TRUE(by_count.full());
  by_count.pop();
  EXPECT_FALSE(by_count.full());

  RequestQueue by_bytes(100, 25);
  by_bytes.push(received("1", v1::Request::kAppendSamples, 20));
  EXPECT_FALSE(by_bytes.full());
  by_bytes.push(received("2", v1::Request::kPing, 5));
  EXPECT_TRUE(by_bytes.full());
  by_bytes.pop();  // the append goes first and frees its 20 bytes
  EXPECT_FALSE(by_bytes.full());
}

}  // namespace
}  // namespace meniscus::daemon
