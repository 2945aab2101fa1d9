// The event log's ids and resume points, and the stream's messages, without HTTP.
#include <gtest/gtest.h>

#include "http/event_stream.hpp"

namespace meniscus::daemon {
namespace {

v1::Event progress_of(std::uint64_t job_id) {
  v1::Event event;
  event.mutable_job_progress()->set_job_id(job_id);
  return event;
}

TEST(EventLog, NumbersEventsAndKeepsTheNewest) {
  EventLog log(3);
  for (std::uint64_t k = 1; k <= 5; ++k)
    log.append("job/" + std::to_string(k) + "/progress", progress_of(k));
  EXPECT_EQ(log.newest_seq(), 5u);
  const EventPage all = log.after(0);
  EXPECT_TRUE(all.gap);  // 1 and 2 are gone
  ASSERT_EQ(all.events.size(), 3u);
  EXPECT_EQ(all.events.front().seq, 3u);
  const EventPage recent = log.after(3);
  EXPECT_FALSE(recent.gap);
  ASSERT_EQ(recent.events.size(), 2u);
  EXPECT_EQ(recent.events[0].seq, 4u);
  EXPECT_EQ(log.after(4, "job/5/").events.size(), 1u);
  EXPECT_EQ(log.after(4, "job/4/").events.size(), 0u);
}

TEST(EventLog, IdsAreThisBootsOnly) {
  EventLog log;
  EXPECT_EQ(log.seq_of(log.id_of(42)), 42u);
  EXPECT_FALSE(log.seq_of("12-3"));
  EXPECT_FALSE(log.seq_of(log.id_of(1) + "x"));
  EXPECT_FALSE(log.seq_of(""));
}

TEST(EventLog, JsonHoldsIdTopicAndEvent) {
  EventLog log;
  log.append("job/7/progress", progress_of(7));
  const std::string json = log.after(0).events.at(0).json;
  EXPECT_EQ(
      json.rfind("{\"id\":\"" + log.id_of(1) + "\",\"topic\":\"job/7/progress\",\"event\":{", 0),
      0u)
      << json;
}

TEST(EventStream, ResumesAfterTheLastIdSeen) {
  EventLog log;
  for (std::uint64_t k = 1; k <= 3; ++k) log.append("t", progress_of(k));
  EventStream stream(log, log.id_of(1));
  const std::string text = stream.next_chunk(std::chrono::milliseconds(0));
  EXPECT_EQ(text.find("hello"), std::string::npos);
  EXPECT_EQ(text.find("id: " + log.id_of(1) + "\n"), std::string::npos);
  EXPECT_NE(text.find("id: " + log.id_of(2) + "\n"), std::string::npos);
  EXPECT_NE(text.find("id: " + log.id_of(3) + "\n"), std::string::npos);
  EXPECT_EQ(stream.next_chunk(std::chrono::milliseconds(0)), "");
  log.append("t", progress_of(4));
  EXPECT_NE(stream.next_chunk(std::chrono::milliseconds(0)).find("id: " + log.id_of(4)),
            std::string::npos);
}

TEST(EventStream, ResetsWhenTheResumePointIsGone) {
  EventLog log(2);
  for (std::uint64_t k = 1; k <= 5; ++k) log.append("t", progress_of(k));
  EventStream stream(log, log.id_of(1));  // 2 and 3 were dropped
  const std::string text = stream.next_chunk(std::chrono::milliseconds(0));
  EXPECT_NE(text.find("id: " + log.id_of(5) + "\nevent: reset\n"), std::string::npos) << text;
}

TEST(EventStream, EndsWhenTheLogStops) {
  EventLog log;
  EventStream stream(log, std::nullopt);
  EXPECT_NE(stream.next_chunk(std::chrono::milliseconds(0)).find("event: hello"),
            std::string::npos);
  log.stop();
  EXPECT_TRUE(stream.finished());
}

}  // namespace
}  // namespace meniscus::daemon
