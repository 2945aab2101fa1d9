#pragma once
// A run's blocks as the ingest commits them, so that a completed block's steady state is found
// without reading the block back from storage (the read cost ten times the analysis). The cache
// answers only for a block it holds whole, every seq of the block's stored range; otherwise (the
// daemon restarted mid-block, a block too long to keep) the caller reads storage, which holds
// the same points.
#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "meniscus/storage/run_store.hpp"

namespace meniscus::daemon {

class BlockSeriesCache {
 public:
  // Beyond this many points (about 120 bytes each) a block is read back from storage instead.
  static constexpr std::size_t kMaxPointsPerBlock = 500'000;

  void name_block(std::uint32_t block, const std::string& name) { blocks_[block].name = name; }

  // A committed sample, with what was stored beside it: a sample without a derived point, or
  // flagged by the instrument, counts for completeness but is not in the series (as in storage).
  void add(const storage::IngestedSample& sample) {
    Block& block = blocks_[sample.raw.block()];
    if (block.too_long) return;
    if (block.points.size() >= kMaxPointsPerBlock) {
      block.too_long = true;
      block.points = {};
      return;
    }
    Point point{.seq = sample.raw.seq(),
                .in_series = sample.derived.has_value() && !sample.raw.marked_invalid()};
    if (point.in_series) {
      const v1::RunSeriesPoint& d = *sample.derived;
      point.values = {d.time_s(),
                      d.strain(),
                      d.mu_eff(),
                      d.solid_fraction(),
                      d.inertial_number(),
                      d.has_reduced_pressure() ? d.reduced_pressure() : 0.0,
                      d.shear_rate_per_s(),
                      d.normal_stress_pa(),
                      d.shear_stress_pa(),
                      sample.raw.gap_m(),
                      sample.raw.torque_nm()};
    }
    block.points.push_back(point);
  }

  // The block's series, in seq order, when the cache holds every seq of `range` (the block's
  // acknowledged samples in storage); nothing otherwise. The block is forgotten either way.
  std::optional<storage::BlockSeries> take(std::uint32_t index, storage::RunStore::SeqRange range) {
    const auto found = blocks_.find(index);
    if (found == blocks_.end()) return std::nullopt;
    Block block = std::move(found->second);
    blocks_.erase(found);
    if (block.too_long || block.name.empty()) return std::nullopt;
    auto& points = block.points;
    // A resent batch adds its samples again: the first copy is the one storage kept.
    std::stable_sort(points.begin(), points.end(),
                     [](const Point& a, const Point& b) { return a.seq < b.seq; });
    points.erase(std::unique(points.begin(), points.end(),
                             [](const Point& a, const Point& b) { return a.seq == b.seq; }),
                 points.end());
    const auto expected = range.last - range.first + 1;
    if (expected <= 0 || static_cast<std::int64_t>(points.size()) != expected ||
        static_cast<std::int64_t>(points.front().seq) != range.first ||
        static_cast<std::int64_t>(points.back().seq) != range.last) {
      return std::nullopt;
    }
    storage::BlockSeries series;
    series.block = index;
    series.name = std::move(block.name);
    std::vector<double>* columns[] = {&series.time_s,           &series.strain,
                                      &series.mu_eff,           &series.solid_fraction,
                                      &series.inertial_number,  &series.reduced_pressure,
                                      &series.shear_rate_per_s, &series.normal_stress_pa,
                                      &series.shear_stress_pa,  &series.gap_m,
                                      &series.torque_nm};
    for (std::vector<double>* column : columns) column->reserve(points.size());
    for (const Point& point : points) {
      if (!point.in_series) continue;
      for (std::size_t c = 0; c < point.values.size(); ++c) columns[c]->push_back(point.values[c]);
    }
    return series;
  }

  // Forgets the blocks before `index`: analysed, or to be read back from storage.
  void drop_before(std::uint32_t index) {
    blocks_.erase(blocks_.begin(), blocks_.lower_bound(index));
  }
  void clear() { blocks_.clear(); }

 private:
  struct Point {
    std::uint64_t seq = 0;
    bool in_series = false;
    // As BlockSeries: time, strain, mu_eff, phi, I, P*, shear rate, sigma_n, tau, gap, torque.
    std::array<double, 11> values{};
  };
  struct Block {
    std::string name;
    std::vector<Point> points;
    bool too_long = false;
  };
  std::map<std::uint32_t, Block> blocks_;
};

}  // namespace meniscus::daemon
