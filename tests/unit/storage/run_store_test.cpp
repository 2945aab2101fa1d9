// Experiment runs' samples: the acknowledged prefix and its block when batches arrive out of order
// or twice, and a block's series read by its seq range.
#include "meniscus/storage/run_store.hpp"

#include <gtest/gtest.h>

#include "meniscus/storage/schema.hpp"
#include "temp_database.hpp"

namespace meniscus::storage {
namespace {

class RunStoreTest : public ::testing::Test {
 protected:
  testing::TempDatabase temp;
  Database db = open_and_migrate(temp.path());
  RunStore store{db};
  std::uint64_t run_id = 0;

  void SetUp() override {
    NewRun run;
    run.request_id = "open-1";
    run.client = "test";
    run.open.mutable_cell()->set_name("cell");
    run.open.mutable_cell()->set_inner_radius_m(0.021);
    run.open.mutable_cell()->set_outer_radius_m(0.045);
    run.open.set_file("log.csv");
    run_id = store.open_run(run).run_id;
  }

  // Samples `from`..`to` of `block`; time_s = seq, gap_m = seq / 1000. Every seq divisible by
  // `no_derived_every` has no derived point, every seq divisible by `invalid_every` is flagged.
  static std::vector<IngestedSample> samples(std::uint64_t from, std::uint64_t to,
                                             std::uint32_t block,
                                             std::uint64_t no_derived_every = 0,
                                             std::uint64_t invalid_every = 0) {
    std::vector<IngestedSample> out;
    for (std::uint64_t seq = from; seq <= to; ++seq) {
      IngestedSample sample;
      sample.raw.set_seq(seq);
      sample.raw.set_block(block);
      sample.raw.set_time_s(static_cast<double>(seq));
      sample.raw.set_gap_m(static_cast<double>(seq) / 1000);
      sample.raw.set_marked_invalid(invalid_every != 0 && seq % invalid_every == 0);
      if (no_derived_every == 0 || seq % no_derived_every != 0) {
        v1::RunSeriesPoint point;
        point.set_seq(seq);
        point.set_block(block);
        point.set_time_s(static_cast<double>(seq));
        point.set_mu_eff(0.3 + static_cast<double>(seq) * 1e-4);
        sample.derived = point;
      }
      out.push_back(sample);
    }
    return out;
  }

  static std::vector<v1::RunBlock> blocks(std::uint32_t count) {
    std::vector<v1::RunBlock> out(count);
    for (std::uint32_t i = 0; i < count; ++i) {
      out[i].set_index(i);
      out[i].set_name("Step " + std::to_string(i + 1));
    }
    return out;
  }
};

TEST_F(RunStoreTest, ABatchThatOvertakesALostOneIsStoredButNotAcknowledged) {
  const auto later = store.append(run_id, blocks(2), samples(6, 10, 1));
  EXPECT_EQ(later.stored, 5u);
  EXPECT_EQ(later.acked_seq, 0u);
  EXPECT_EQ(later.acked_block, 0u);

  const auto partial = store.append(run_id, blocks(2), samples(1, 3, 0));
  EXPECT_EQ(partial.acked_seq, 3u);
  EXPECT_EQ(partial.acked_block, 0u);  // block 0 is not known to be complete

  // The lost batch resent whole: its first three samples are duplicates, the gap closes.
  const auto resent = store.append(run_id, blocks(2), samples(1, 5, 0));
  EXPECT_EQ(resent.stored, 2u);
  EXPECT_EQ(resent.duplicates, 3u);
  EXPECT_EQ(resent.acked_seq, 10u);
  EXPECT_EQ(resent.acked_block, 1u);

  const auto again = store.append(run_id, blocks(2), samples(6, 10, 1));
  EXPECT_EQ(again.stored, 0u);
  EXPECT_EQ(again.duplicates, 5u);
  EXPECT_EQ(again.acked_seq, 10u);
  EXPECT_EQ(again.acked_block, 1u);
  EXPECT_EQ(store.find_run(run_id)->points(), 10u);
  EXPECT_EQ(store.find_run(run_id)->highest_seq(), 10u);
}

TEST_F(RunStoreTest, ABlocksSeriesHoldsItsOwnDerivedUnflaggedPointsInOrder) {
  // Blocks 0, 1, 2 of 40, 25 and 35 samples, block 1 sent in two batches, the second first.
  store.append(run_id, blocks(3), samples(1, 40, 0));
  store.append(run_id, blocks(3), samples(56, 65, 1, 4, 5));
  store.append(run_id, blocks(3), samples(41, 55, 1, 4, 5));
  store.append(run_id, blocks(3), samples(66, 100, 2));

  std::vector<double> expected_time, expected_gap;
  for (std::uint64_t seq = 41; seq <= 65; ++seq) {
    if (seq % 4 == 0 || seq % 5 == 0) continue;  // no derived point, or flagged
    expected_time.push_back(static_cast<double>(seq));
    expected_gap.push_back(static_cast<double>(seq) / 1000);
  }
  const BlockSeries series = store.block_series(run_id, 1);
  EXPECT_EQ(series.name, "Step 2");
  EXPECT_EQ(series.time_s, expected_time);
  EXPECT_EQ(series.gap_m, expected_gap);
  ASSERT_EQ(series.mu_eff.size(), expected_time.size());
  EXPECT_DOUBLE_EQ(series.mu_eff.front(), 0.3 + 41e-4);

  EXPECT_EQ(store.block_series(run_id, 0).time_s.size(), 40u);
  const BlockSeries last = store.block_series(run_id, 2);
  ASSERT_EQ(last.time_s.size(), 35u);
  EXPECT_EQ(last.time_s.front(), 66.0);
  EXPECT_EQ(last.time_s.back(), 100.0);
  EXPECT_TRUE(store.block_series(run_id, 3).time_s.empty());
}

}  // namespace
}  // namespace meniscus::storage
