#pragma once
// How the parallel phases of a step are shared between threads: consecutive ranges of chunks of
// grains, one per thread, whose bounds follow the measured times. Equal counts of grains or pairs
// are not equal work: the threads that read what another core has just written (positions near
// their range's edges, pair outputs across the periodic boundary) wait on those cache lines. The
// results do not depend on the bounds (every chunk's sums are made in a fixed order), only the
// speed does.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace meniscus::dem {

class WorkSplit {
 public:
  WorkSplit() = default;
  // `bounds`: part t owns chunks [bounds[t], bounds[t + 1]); bounds.front() == 0, back() == chunks.
  explicit WorkSplit(std::vector<std::size_t> bounds)
      : bounds_(std::move(bounds)), seconds_(parts(), 0.0) {}

  std::size_t parts() const { return bounds_.empty() ? 0 : bounds_.size() - 1; }
  std::size_t begin(std::size_t part) const { return bounds_[part]; }
  std::size_t end(std::size_t part) const { return bounds_[part + 1]; }
  const std::vector<std::size_t>& bounds() const { return bounds_; }

  // Adds to a part's time for its chunks this step (written by its own thread; a step's phases
  // that share the split add up).
  void record(std::size_t part, double seconds) { seconds_[part] += seconds; }

  // After the step: smooth the times (the VM's hiccups last a step or two) and move each bound
  // by one chunk towards the slower neighbour's side when the imbalance exceeds one chunk's time.
  // True when a bound moved.
  bool rebalance() {
    if (parts() < 2) {
      seconds_.assign(parts(), 0.0);
      return false;
    }
    if (smoothed_.empty()) smoothed_ = seconds_;
    for (std::size_t t = 0; t < parts(); ++t) {
      smoothed_[t] += kSmoothing * (seconds_[t] - smoothed_[t]);
      seconds_[t] = 0;
    }
    bool moved = false;
    for (std::size_t t = 1; t < parts(); ++t) {
      const std::size_t left = end(t - 1) - begin(t - 1), right = end(t) - begin(t);
      if (left == 0 || right == 0) continue;
      const double per_chunk = 0.5 * (smoothed_[t - 1] / static_cast<double>(left) +
                                      smoothed_[t] / static_cast<double>(right));
      const double excess = smoothed_[t - 1] - smoothed_[t];
      if (excess > per_chunk && left > 1) {
        --bounds_[t];
        shift(t - 1, t, per_chunk);
        moved = true;
      } else if (-excess > per_chunk && right > 1) {
        ++bounds_[t];
        shift(t, t - 1, per_chunk);
        moved = true;
      }
    }
    return moved;
  }

 private:
  static constexpr double kSmoothing = 0.05;  // ~20 steps of memory

  // The moved chunk's time goes with it, so the next step does not move the bound again before
  // the new times come in.
  void shift(std::size_t from, std::size_t to, double seconds) {
    smoothed_[from] -= seconds;
    smoothed_[to] += seconds;
  }

  std::vector<std::size_t> bounds_;
  std::vector<double> seconds_;
  std::vector<double> smoothed_;
};

// Bounds giving each of `parts` an equal number of chunks (the start of an adaptive split).
inline std::vector<std::size_t> equal_chunk_bounds(std::size_t chunks, int parts) {
  const std::size_t count = static_cast<std::size_t>(std::max(parts, 1));
  std::vector<std::size_t> bounds(count + 1);
  for (std::size_t t = 0; t <= count; ++t) bounds[t] = chunks * t / count;
  return bounds;
}

// Bounds giving each of `parts` about the same number of pairs, from a half list's row starts
// (size rows + 1): rows differ in length (the top cells' rows also hold the pairs across the
// sliding boundary), so equal rows are not equal work.
inline std::vector<std::size_t> split_chunks_by_pairs(const std::vector<std::uint32_t>& row_start,
                                                      std::size_t chunk_rows, int parts) {
  const std::size_t n = row_start.size() - 1;
  const std::size_t chunks = (n + chunk_rows - 1) / chunk_rows;
  const std::size_t count = static_cast<std::size_t>(std::max(parts, 1));
  std::vector<std::size_t> bounds(count + 1, chunks);
  bounds[0] = 0;
  const double total = static_cast<double>(row_start[n]);
  auto pairs_before = [&](std::size_t chunk) {
    return static_cast<double>(row_start[std::min(n, chunk * chunk_rows)]);
  };
  std::size_t c = 0;
  for (std::size_t t = 1; t < count; ++t) {
    // The first chunk boundary at or past t/parts of the pairs, moved back by one chunk when
    // that lands nearer the ideal share.
    const double target = total * static_cast<double>(t) / static_cast<double>(count);
    while (c < chunks && pairs_before(c) < target) ++c;
    if (c > bounds[t - 1] && target - pairs_before(c - 1) < pairs_before(c) - target) --c;
    bounds[t] = std::max(c, bounds[t - 1]);
  }
  return bounds;
}

}  // namespace meniscus::dem
