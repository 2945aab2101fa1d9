#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "meniscus/common/error.hpp"
#include "meniscus/rheology/steady_state.hpp"

namespace meniscus::rheology {
namespace {

double mean_of(std::span<const double> values) {
  double sum = 0.0;
  for (double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

// Sample standard deviation (n - 1) about `mean`, in two passes for accuracy.
double standard_deviation_of(std::span<const double> values, double mean) {
  double sum_squares = 0.0;
  for (double v : values) sum_squares += (v - mean) * (v - mean);
  return std::sqrt(sum_squares / static_cast<double>(values.size() - 1));
}

}  // namespace

Statistic block_statistic(std::span<const double> values, std::size_t blocks) {
  if (values.empty()) throw InputError("values", "cannot average an empty series");
  if (blocks < 2) throw InputError("blocks", "need at least 2 blocks for an error estimate");
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      throw InputError("values", "sample " + std::to_string(i) + " is not finite");

  Statistic statistic;
  statistic.count = values.size();
  statistic.mean = mean_of(values);
  if (values.size() == 1) {
    constexpr double unknown = std::numeric_limits<double>::quiet_NaN();
    statistic.standard_deviation = unknown;
    statistic.standard_error = unknown;
    statistic.blocks_used = 1;
    return statistic;
  }
  statistic.standard_deviation = standard_deviation_of(values, statistic.mean);

  // Blocks of nearly equal length (they differ by at most one sample): no sample is dropped.
  const std::size_t n = values.size();
  const std::size_t used = std::min(blocks, n);
  std::vector<double> block_means(used);
  for (std::size_t b = 0; b < used; ++b) {
    const std::size_t begin = b * n / used;
    const std::size_t end = (b + 1) * n / used;
    block_means[b] = mean_of(values.subspan(begin, end - begin));
  }
  const double mean_of_blocks = mean_of(block_means);
  statistic.standard_error =
      standard_deviation_of(block_means, mean_of_blocks) / std::sqrt(static_cast<double>(used));
  statistic.blocks_used = used;
  return statistic;
}

}  // namespace meniscus::rheology
