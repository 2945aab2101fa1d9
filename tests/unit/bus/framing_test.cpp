// Frames <-> messages: every input gives a request or the Error that answers it.
#include "meniscus/bus/framing.hpp"

#include <gtest/gtest.h>

#include <random>

namespace meniscus::bus {
namespace {

Frames frames_of(std::initializer_list<std::string> parts) {
  Frames frames;
  for (const auto& part : parts) frames.push_back(to_frame(part));
  return frames;
}

std::string submit_bytes(const std::string& request_id) {
  v1::Request request;
  request.set_request_id(request_id);
  request.mutable_submit_job()->mutable_scene()->set_name("a scene");
  request.mutable_submit_job()->set_priority(3);
  return request.SerializeAsString();
}

TEST(Framing, ADealerRequestIsDecodedAndItsReplyRoutedBack) {
  Frames frames = frames_of({"peer-1", submit_bytes("r1")});
  RoutedRequest routed = decode_routed_request(frames);
  ASSERT_TRUE(routed.request);
  EXPECT_EQ(routed.request->request_id(), "r1");
  EXPECT_EQ(routed.request->submit_job().priority(), 3);
  ASSERT_EQ(routed.return_path.size(), 1u);

  v1::Reply reply;
  reply.set_request_id("r1");
  reply.mutable_pong()->set_workers(2);
  const Frames out = encode_routed_reply(std::move(routed.return_path), reply);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].to_string(), "peer-1");
  const auto decoded = decode_reply(Frames{});
  EXPECT_FALSE(decoded);
  Frames client_side;
  client_side.push_back(to_frame(out[1].to_string_view()));
  const auto back = decode_reply(client_side);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->pong().workers(), 2u);
}

TEST(Framing, AReqStyleDelimiterIsKeptOnTheWayBack) {
  Frames frames = frames_of({"peer", "", submit_bytes("r2")});
  RoutedRequest routed = decode_routed_request(frames);
  ASSERT_TRUE(routed.request);
  ASSERT_EQ(routed.return_path.size(), 2u);
  EXPECT_EQ(routed.return_path[1].size(), 0u);
  const Frames out = encode_routed_reply(std::move(routed.return_path), v1::Reply{});
  ASSERT_EQ(out.size(), 3u);
  const auto reply = decode_reply(frames_of({"", out[2].to_string()}));
  EXPECT_TRUE(reply);
}

TEST(Framing, TheWrongNumberOfFramesIsMalformed) {
  const std::vector<std::vector<std::string>> cases = {
      {"peer"}, {"peer", "a", "b", "c"}, {"peer", "x", submit_bytes("r")}};
  for (const auto& parts : cases) {
    Frames frames;
    for (const auto& part : parts) frames.push_back(to_frame(part));
    RoutedRequest routed = decode_routed_request(frames);
    EXPECT_FALSE(routed.request);
    EXPECT_EQ(routed.error.code(), v1::Error::MALFORMED);
    EXPECT_EQ(routed.return_path.size(), 1u);  // still answerable
  }
  Frames none;
  EXPECT_EQ(decode_routed_request(none).error.code(), v1::Error::MALFORMED);
}

TEST(Framing, ARequestWithoutABodyIsAnUnknownBody) {
  v1::Request request;
  request.set_request_id("r3");
  Frames frames = frames_of({"peer", request.SerializeAsString()});
  RoutedRequest routed = decode_routed_request(frames);
  EXPECT_FALSE(routed.request);
  EXPECT_EQ(routed.error.code(), v1::Error::UNKNOWN_BODY);
  EXPECT_EQ(routed.request_id, "r3");
}

TEST(Framing, ATruncatedRequestIsMalformedButKeepsItsId) {
  const std::string bytes = submit_bytes("r4");
  Frames frames = frames_of({"peer", bytes.substr(0, bytes.size() - 3)});
  RoutedRequest routed = decode_routed_request(frames);
  EXPECT_FALSE(routed.request);
  EXPECT_EQ(routed.error.code(), v1::Error::MALFORMED);
  EXPECT_EQ(routed.request_id, "r4");
}

TEST(Framing, AnIdThatIsNotTextIsNotEchoed) {
  v1::Request request;
  request.set_request_id("ok-id");
  std::string bytes = request.SerializeAsString() + "\x52";  // truncated: field 10, no length
  bytes[3] = '\xff';
  Frames frames = frames_of({"peer", bytes});
  RoutedRequest routed = decode_routed_request(frames);
  EXPECT_FALSE(routed.request);
  EXPECT_EQ(routed.request_id, "");
  v1::Reply reply = error_reply(routed.request_id, routed.error.code(), routed.error.message());
  v1::Reply parsed;
  EXPECT_TRUE(parsed.ParseFromString(reply.SerializeAsString()));
}

TEST(Framing, RandomBytesNeverThrow) {
  std::mt19937 random(42);
  for (int i = 0; i < 2000; ++i) {
    std::string bytes(random() % 64, '\0');
    for (auto& byte : bytes) byte = static_cast<char>(random());
    Frames frames = frames_of({"peer", bytes});
    RoutedRequest routed;
    EXPECT_NO_THROW(routed = decode_routed_request(frames));
    EXPECT_TRUE(routed.request || routed.error.code() != v1::Error::CODE_UNSPECIFIED);
    // Whatever came in, the reply can be read back.
    v1::Reply reply = error_reply(routed.request_id, v1::Error::MALFORMED, "x");
    v1::Reply parsed;
    EXPECT_TRUE(parsed.ParseFromString(reply.SerializeAsString()));
  }
}

TEST(Framing, EventsCarryTheirTopic) {
  v1::Event event;
  event.mutable_job_progress()->set_job_id(12);
  event.mutable_job_progress()->set_strain(0.5);
  const auto decoded = decode_event(encode_event(job_progress_topic(12), event));
  ASSERT_TRUE(decoded);
  EXPECT_EQ(decoded->topic, "job/12/progress");
  EXPECT_EQ(decoded->event.job_progress().strain(), 0.5);
  EXPECT_EQ(job_done_topic(12), "job/12/done");
  EXPECT_TRUE(job_done_topic(12).starts_with(job_topic_prefix(12)));
  EXPECT_FALSE(job_done_topic(123).starts_with(job_topic_prefix(12)));
  EXPECT_FALSE(decode_event(frames_of({"job/1/done"})));
}

TEST(Framing, JobStatesHaveTheirPublicNames) {
  EXPECT_EQ(job_state_name(v1::JOB_STATE_QUEUED), "queued");
  EXPECT_EQ(job_state_name(v1::JOB_STATE_RUNNING), "running");
  EXPECT_EQ(job_state_name(v1::JOB_STATE_DONE), "done");
  EXPECT_EQ(job_state_name(v1::JOB_STATE_FAILED), "failed");
  EXPECT_EQ(job_state_name(v1::JOB_STATE_CANCELLED), "cancelled");
}

}  // namespace
}  // namespace meniscus::bus
