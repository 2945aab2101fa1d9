// The ingest's cache of committed blocks gives exactly the series storage gives for the same
// appends (out of order, resent, flagged and underived samples), and nothing for a block it does
// not hold whole.
#include "block_series_cache.hpp"

#include <gtest/gtest.h>

#include <random>
#include <utility>
#include <vector>

#include "meniscus/storage/schema.hpp"
#include "temp_database.hpp"

namespace meniscus::daemon {
namespace {

using storage::IngestedSample;

// Sample `seq` of `block` with values that differ per seq and per column; every 7th without a
// derived point (no rheology), every 11th flagged by the instrument, every 13th without P*.
IngestedSample sample(std::uint64_t seq, std::uint32_t block) {
  const double x = static_cast<double>(seq);
  IngestedSample s;
  s.raw.set_seq(seq);
  s.raw.set_block(block);
  s.raw.set_time_s(0.5 * x);
  s.raw.set_gap_m(0.0098 + 1e-7 * x);
  s.raw.set_torque_nm(0.03 + 1e-6 * x);
  s.raw.set_marked_invalid(seq % 11 == 0);
  if (seq % 7 != 0) {
    v1::RunSeriesPoint d;
    d.set_seq(seq);
    d.set_block(block);
    d.set_time_s(0.5 * x);
    d.set_strain(0.01 * x);
    d.set_mu_eff(0.28 + 1e-5 * x);
    d.set_solid_fraction(0.61 - 1e-6 * x);
    d.set_inertial_number(1e-4 * (1 + 1e-3 * x));
    if (seq % 13 != 0) d.set_reduced_pressure(4.83 + 1e-4 * x);
    d.set_shear_rate_per_s(0.17 + 1e-4 * x);
    d.set_normal_stress_pa(625 + 1e-2 * x);
    d.set_shear_stress_pa(178 + 1e-2 * x);
    s.derived = d;
  }
  return s;
}

std::vector<v1::RunBlock> run_blocks(std::uint32_t count) {
  std::vector<v1::RunBlock> out(count);
  for (std::uint32_t i = 0; i < count; ++i) {
    out[i].set_index(i);
    out[i].set_name("Step " + std::to_string(i + 1));
  }
  return out;
}

using Series = std::vector<double> storage::BlockSeries::*;
constexpr std::pair<const char*, Series> series_columns[] = {
    {"time_s", &storage::BlockSeries::time_s},
    {"strain", &storage::BlockSeries::strain},
    {"mu_eff", &storage::BlockSeries::mu_eff},
    {"solid_fraction", &storage::BlockSeries::solid_fraction},
    {"inertial_number", &storage::BlockSeries::inertial_number},
    {"reduced_pressure", &storage::BlockSeries::reduced_pressure},
    {"shear_rate_per_s", &storage::BlockSeries::shear_rate_per_s},
    {"normal_stress_pa", &storage::BlockSeries::normal_stress_pa},
    {"shear_stress_pa", &storage::BlockSeries::shear_stress_pa},
    {"gap_m", &storage::BlockSeries::gap_m},
    {"torque_nm", &storage::BlockSeries::torque_nm},
};

void expect_same(const storage::BlockSeries& a, const storage::BlockSeries& b) {
  EXPECT_EQ(a.block, b.block);
  EXPECT_EQ(a.name, b.name);
  for (const auto& [name, series] : series_columns) EXPECT_EQ(a.*series, b.*series) << name;
}

class BlockSeriesCacheTest : public ::testing::Test {
 protected:
  storage::testing::TempDatabase temp;
  storage::Database db = storage::open_and_migrate(temp.path());
  storage::RunStore store{db};
  BlockSeriesCache cache;
  std::uint64_t run_id = 0;

  void SetUp() override {
    storage::NewRun run;
    run.request_id = "open-1";
    run.client = "test";
    run.open.mutable_cell()->set_name("cell");
    run.open.mutable_cell()->set_inner_radius_m(0.021);
    run.open.mutable_cell()->set_outer_radius_m(0.045);
    run_id = store.open_run(run).run_id;
  }

  // Appends samples `seqs` (block = seq / per_block) to storage and, once committed, the cache.
  void append(const std::vector<std::uint64_t>& seqs, std::uint64_t per_block) {
    std::vector<IngestedSample> samples;
    for (const auto seq : seqs) {
      samples.push_back(sample(seq, static_cast<std::uint32_t>((seq - 1) / per_block)));
    }
    const auto blocks = run_blocks(4);
    store.append(run_id, blocks, samples);
    for (const auto& block : blocks) cache.name_block(block.index(), block.name());
    for (const auto& s : samples) cache.add(s);
  }
};

TEST_F(BlockSeriesCacheTest, ShuffledAndResentBatchesGiveStoragesSeries) {
  // Four blocks of 250, in batches of 40 sent in a shuffled order, a fifth of them twice.
  std::vector<std::vector<std::uint64_t>> batches;
  for (std::uint64_t first = 1; first <= 1000; first += 40) {
    std::vector<std::uint64_t> batch;
    for (std::uint64_t seq = first; seq < first + 40 && seq <= 1000; ++seq) batch.push_back(seq);
    batches.push_back(batch);
  }
  std::mt19937 random(5);
  std::shuffle(batches.begin(), batches.end(), random);
  for (std::size_t i = 0; i < batches.size(); ++i) {
    append(batches[i], 250);
    if (i % 5 == 2) append(batches[i], 250);
  }
  for (std::uint32_t block = 0; block < 4; ++block) {
    SCOPED_TRACE(block);
    const auto from_storage = store.block_series(run_id, block);
    ASSERT_GT(from_storage.time_s.size(), 150u);
    ASSERT_LT(from_storage.time_s.size(), 250u);  // underived and flagged points left out
    const auto cached = cache.take(block, store.block_seq_range(run_id, block));
    ASSERT_TRUE(cached);
    expect_same(*cached, from_storage);
    EXPECT_FALSE(cache.take(block, store.block_seq_range(run_id, block)));  // taken once
  }
}

TEST_F(BlockSeriesCacheTest, ABlockItDoesNotHoldWholeIsLeftToStorage) {
  // Block 0's first 100 samples went to storage before the cache existed (a daemon restart).
  std::vector<std::uint64_t> before, after;
  for (std::uint64_t seq = 1; seq <= 100; ++seq) before.push_back(seq);
  for (std::uint64_t seq = 101; seq <= 500; ++seq) after.push_back(seq);
  append(before, 250);
  cache.clear();
  append(after, 250);
  EXPECT_FALSE(cache.take(0, store.block_seq_range(run_id, 0)));
  const auto whole = cache.take(1, store.block_seq_range(run_id, 1));
  ASSERT_TRUE(whole);
  expect_same(*whole, store.block_series(run_id, 1));

  // A block without its name, and dropped blocks, give nothing either.
  cache.add(sample(501, 2));
  cache.drop_before(3);
  EXPECT_FALSE(cache.take(2, store.block_seq_range(run_id, 2)));
}

TEST_F(BlockSeriesCacheTest, ABlockTooLongToKeepIsLeftToStorage) {
  BlockSeriesCache small;
  small.name_block(0, "long");
  for (std::uint64_t seq = 1; seq <= BlockSeriesCache::kMaxPointsPerBlock + 1; ++seq) {
    small.add(sample(seq, 0));
  }
  storage::RunStore::SeqRange range;
  range.first = 1;
  range.last = static_cast<std::int64_t>(BlockSeriesCache::kMaxPointsPerBlock + 1);
  EXPECT_FALSE(small.take(0, range));
}

}  // namespace
}  // namespace meniscus::daemon
