// Several requests in flight on one DEALER against a scripted ROUTER: replies matched by id in any
// order, late replies after a reset dropped, timeouts.
#include "meniscus/bus/pipeline.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <mutex>
#include <set>

#include "scripted_router.hpp"

namespace meniscus::bus {
namespace {

ClientOptions options_for(const std::string& endpoint) {
  ClientOptions options;
  options.endpoint = endpoint;
  options.client_name = "tester@lab";
  return options;
}

v1::Reply pong_for(const v1::Request& request, std::uint32_t workers = 3) {
  v1::Reply reply;
  reply.set_request_id(request.request_id());
  reply.mutable_pong()->set_workers(workers);
  return reply;
}

v1::Request ping() {
  v1::Request request;
  request.mutable_ping();
  return request;
}

TEST(Pipeline, RequestsInFlightGetTheirRepliesInAnyOrder) {
  // The router holds the first two requests and answers all three, last first, on the third:
  // so the three were all in flight at once.
  std::mutex mutex;
  std::vector<v1::Request> held;
  ScriptedRouter router([&](const v1::Request& request, int count) {
    std::lock_guard lock(mutex);
    held.push_back(request);
    if (count < 3) return std::vector<v1::Reply>{};
    return std::vector<v1::Reply>{pong_for(held[2], 2), pong_for(held[0], 0), pong_for(held[1], 1)};
  });
  Pipeline pipeline(options_for(router.endpoint()));
  std::vector<std::string> ids;
  for (int i = 0; i < 3; ++i) ids.push_back(pipeline.send(ping()));
  EXPECT_EQ(pipeline.in_flight(), 3u);
  EXPECT_EQ(std::set<std::string>(ids.begin(), ids.end()).size(), 3u);

  std::vector<std::string> replied;
  for (int i = 0; i < 3; ++i) {
    const auto reply = pipeline.receive(std::chrono::seconds(5));
    ASSERT_TRUE(reply) << "reply " << i;
    // Each reply is the one to its own request (the router numbered them by arrival).
    const auto at = std::find(ids.begin(), ids.end(), reply->request_id());
    ASSERT_NE(at, ids.end());
    EXPECT_EQ(reply->pong().workers(), static_cast<std::uint32_t>(at - ids.begin()));
    replied.push_back(reply->request_id());
  }
  EXPECT_EQ(replied, (std::vector<std::string>{ids[2], ids[0], ids[1]}));
  EXPECT_EQ(pipeline.in_flight(), 0u);
  EXPECT_FALSE(pipeline.receive(std::chrono::milliseconds(50)));
}

TEST(Pipeline, RequestsCarryAnIdAndTheClientName) {
  std::mutex mutex;
  std::vector<v1::Request> seen;
  ScriptedRouter router([&](const v1::Request& request, int) {
    std::lock_guard lock(mutex);
    seen.push_back(request);
    return pong_for(request);
  });
  Pipeline pipeline(options_for(router.endpoint()));
  v1::Request given = ping();
  given.set_request_id("mine");
  EXPECT_EQ(pipeline.send(given), "mine");
  const std::string fresh = pipeline.send(ping());
  EXPECT_EQ(fresh.size(), 32u);
  for (int i = 0; i < 2; ++i) ASSERT_TRUE(pipeline.receive(std::chrono::seconds(5)));
  std::lock_guard lock(mutex);
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0].request_id(), "mine");
  EXPECT_EQ(seen[1].request_id(), fresh);
  EXPECT_EQ(seen[1].client(), "tester@lab");
}

TEST(Pipeline, ALateReplyToARequestForgottenByResetIsDropped) {
  // The first request is answered only together with the second, after the client reset and
  // resent on a new socket; the router sends the late answer first.
  std::mutex mutex;
  std::string first_id;
  ScriptedRouter router([&](const v1::Request& request, int count) {
    std::lock_guard lock(mutex);
    if (count == 1) {
      first_id = request.request_id();
      return std::vector<v1::Reply>{};
    }
    v1::Reply late = pong_for(request, 99);
    late.set_request_id(first_id);
    return std::vector<v1::Reply>{late, pong_for(request, 7)};
  });
  Pipeline pipeline(options_for(router.endpoint()));
  pipeline.send(ping());
  EXPECT_FALSE(pipeline.receive(std::chrono::milliseconds(200)));
  EXPECT_EQ(pipeline.in_flight(), 1u);
  pipeline.reset();
  EXPECT_EQ(pipeline.in_flight(), 0u);
  const std::string second = pipeline.send(ping());
  const auto reply = pipeline.receive(std::chrono::seconds(5));
  ASSERT_TRUE(reply);
  EXPECT_EQ(reply->request_id(), second);
  EXPECT_EQ(reply->pong().workers(), 7u);
  EXPECT_FALSE(pipeline.receive(std::chrono::milliseconds(50)));
}

TEST(Pipeline, AnUnansweredRequestTimesOut) {
  ScriptedRouter router([](const v1::Request&, int) -> std::optional<v1::Reply> { return {}; });
  Pipeline pipeline(options_for(router.endpoint()));
  EXPECT_FALSE(pipeline.receive(std::chrono::milliseconds(10)));  // nothing sent yet
  pipeline.send(ping());
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(pipeline.receive(std::chrono::milliseconds(150)));
  const auto waited = std::chrono::steady_clock::now() - start;
  EXPECT_GE(waited, std::chrono::milliseconds(140));
  EXPECT_LT(waited, std::chrono::seconds(2));
  EXPECT_EQ(pipeline.in_flight(), 1u);
}

}  // namespace
}  // namespace meniscus::bus
