// The acquisition client's outbox: what a client wrote before it died is what a restarted client
// reads back (run id, acknowledged sequence, samples still to resend, their blocks), and a
// finished run leaves nothing behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "outbox.hpp"

namespace meniscus::cli {
namespace {

class OutboxTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("meniscus-outbox-" + std::to_string(std::random_device{}()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path path() const { return dir_ / "outbox"; }

  // What a client writes first: the export it opened and the run the daemon gave it.
  static void open_run(Outbox& outbox, const std::string& request_id, std::uint64_t run_id) {
    outbox.record_open(request_id, "log.csv");
    outbox.record_run(run_id);
  }

  static v1::AppendSamples batch(std::uint64_t first_seq, int count, std::uint32_t block) {
    v1::AppendSamples b;
    b.set_run_id(7);
    for (int k = 0; k < count; ++k) {
      v1::RunSample* s = b.add_samples();
      s->set_seq(first_seq + static_cast<std::uint64_t>(k));
      s->set_block(block);
    }
    v1::RunBlock* info = b.add_blocks();
    info->set_index(block);
    info->set_name("step " + std::to_string(block));
    return b;
  }

  std::filesystem::path dir_;
};

TEST_F(OutboxTest, ANewOutboxHasNothingToResume) {
  Outbox outbox(path());
  EXPECT_FALSE(outbox.resumed());
  EXPECT_EQ(outbox.run_id(), 0u);
  EXPECT_TRUE(outbox.unacknowledged().empty());
}

TEST_F(OutboxTest, ARestartedClientGetsBackWhatTheDaemonHasNotAcknowledged) {
  {
    Outbox outbox(path());
    open_run(outbox, "request-1", 7);
    outbox.record_batch(batch(1, 3, 0));
    outbox.record_batch(batch(4, 2, 1));
    outbox.record_ack(2);
    EXPECT_EQ(outbox.unacknowledged().size(), 3u);  // seq 3, 4, 5
  }                                                 // the client dies here
  Outbox again(path());
  EXPECT_TRUE(again.resumed());
  EXPECT_EQ(again.open_request_id(), "request-1");
  EXPECT_EQ(again.run_id(), 7u);
  EXPECT_EQ(again.acked_seq(), 2u);
  EXPECT_EQ(again.highest_written_seq(), 5u);
  ASSERT_EQ(again.unacknowledged().size(), 3u);
  EXPECT_EQ(again.unacknowledged().begin()->first, 3u);
  EXPECT_EQ(again.unacknowledged().rbegin()->first, 5u);
  EXPECT_EQ(again.blocks().size(), 2u);
  EXPECT_EQ(again.blocks().at(1).name(), "step 1");
  // Acknowledging the rest empties it, and that too survives a restart.
  again.record_ack(5);
  EXPECT_TRUE(again.unacknowledged().empty());
  Outbox third(path());
  EXPECT_EQ(third.acked_seq(), 5u);
  EXPECT_TRUE(third.unacknowledged().empty());
}

TEST_F(OutboxTest, AFinishedRunLeavesNoFile) {
  Outbox outbox(path());
  open_run(outbox, "request-2", 9);
  outbox.remove();
  EXPECT_FALSE(std::filesystem::exists(path()));
  EXPECT_FALSE(Outbox(path()).resumed());
}

TEST_F(OutboxTest, TheDefaultPlaceIsOneFilePerExport) {
  EXPECT_NE(Outbox::default_path("/data/a.csv"), Outbox::default_path("/data/b.csv"));
  EXPECT_EQ(Outbox::default_path("/data/a.csv"), Outbox::default_path("/data/a.csv"));
}

}  // namespace
}  // namespace meniscus::cli
