// The client library against a scripted ROUTER on loopback.
#include "meniscus/bus/client.hpp"

#include <gtest/gtest.h>

#include "scripted_router.hpp"

namespace meniscus::bus {
namespace {

ClientOptions options_for(const std::string& endpoint, int timeout_ms = 2000, int attempts = 3) {
  ClientOptions options;
  options.endpoint = endpoint;
  options.timeout = std::chrono::milliseconds(timeout_ms);
  options.attempts = attempts;
  return options;
}

v1::Reply pong_for(const v1::Request& request) {
  v1::Reply reply;
  reply.set_request_id(request.request_id());
  reply.mutable_pong()->set_workers(3);
  return reply;
}

TEST(Client, ARequestGetsItsReply) {
  ScriptedRouter router([](const v1::Request& request, int) { return pong_for(request); });
  Client client(options_for(router.endpoint()));
  EXPECT_EQ(client.ping().workers(), 3u);
}

TEST(Client, ARequestCarriesAnIdAndTheClientName) {
  std::string seen_id, seen_client;
  ScriptedRouter router([&](const v1::Request& request, int) {
    seen_id = request.request_id();
    seen_client = request.client();
    return pong_for(request);
  });
  ClientOptions options = options_for(router.endpoint());
  options.client_name = "tester@lab";
  Client client(options);
  client.ping();
  EXPECT_EQ(seen_id.size(), 32u);
  EXPECT_EQ(seen_client, "tester@lab");
}

TEST(Client, AnErrorReplyBecomesARequestError) {
  ScriptedRouter router([](const v1::Request& request, int) {
    return error_reply(request.request_id(), v1::Error::NOT_FOUND, "no job 9", "job_id");
  });
  Client client(options_for(router.endpoint()));
  try {
    client.get_job(9);
    FAIL() << "expected a RequestError";
  } catch (const RequestError& e) {
    EXPECT_EQ(e.error().code(), v1::Error::NOT_FOUND);
    EXPECT_STREQ(e.what(), "no job 9");
    EXPECT_EQ(e.error().field(), "job_id");
  }
}

TEST(Client, AnUnansweredAttemptIsResentWithTheSameId) {
  std::vector<std::string> ids;
  ScriptedRouter router([&](const v1::Request& request, int count) -> std::optional<v1::Reply> {
    ids.push_back(request.request_id());
    if (count == 1) return std::nullopt;  // lost
    return pong_for(request);
  });
  Client client(options_for(router.endpoint(), 200));
  client.ping();
  ASSERT_EQ(ids.size(), 2u);
  EXPECT_EQ(ids[0], ids[1]);
}

TEST(Client, NoDaemonMeansABusErrorAfterTheAttempts) {
  ScriptedRouter router([](const v1::Request&, int) -> std::optional<v1::Reply> { return {}; });
  Client client(options_for(router.endpoint(), 100, 2));
  const auto start = std::chrono::steady_clock::now();
  EXPECT_THROW(client.ping(), BusError);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(2));
  EXPECT_EQ(router.requests(), 2);
}

TEST(Client, AReplyToAnotherRequestIsIgnored) {
  ScriptedRouter router([](const v1::Request& request, int count) {
    v1::Reply reply = pong_for(request);
    if (count == 1) reply.set_request_id("someone else");
    return reply;
  });
  Client client(options_for(router.endpoint(), 200));
  EXPECT_EQ(client.ping().workers(), 3u);
}

TEST(EventSubscriber, ReceivesTheTopicsItSubscribedTo) {
  zmq::context_t context(1);
  zmq::socket_t publisher(context, zmq::socket_type::pub);
  publisher.set(zmq::sockopt::linger, 0);
  publisher.bind("tcp://127.0.0.1:*");
  EventSubscriber subscriber(publisher.get(zmq::sockopt::last_endpoint));
  subscriber.subscribe(job_topic_prefix(5));
  v1::Event event;
  event.mutable_job_done()->set_job_id(5);
  // PUB drops until the subscription has arrived: publish until something is received.
  std::optional<TopicEvent> received;
  for (int i = 0; i < 100 && !received; ++i) {
    zmq::send_multipart(publisher, encode_event(job_done_topic(55), event));  // not subscribed
    zmq::send_multipart(publisher, encode_event(job_done_topic(5), event));
    received = subscriber.receive(std::chrono::milliseconds(20));
  }
  ASSERT_TRUE(received);
  EXPECT_EQ(received->topic, "job/5/done");
  EXPECT_EQ(received->event.job_done().job_id(), 5u);
  EXPECT_FALSE(subscriber.receive(std::chrono::milliseconds(0)) &&
               subscriber.receive(std::chrono::milliseconds(0))->topic == "job/55/done");
}

}  // namespace
}  // namespace meniscus::bus
