// find_steady_window: the drift criterion documented in steady_state.hpp.
#include <algorithm>
#include <cmath>
#include <string>

#include "meniscus/common/error.hpp"
#include "meniscus/rheology/steady_state.hpp"
#include "meniscus/rheology/student_t.hpp"

namespace meniscus::rheology {
namespace {

// Prefix sums of one series about its mean, so that any block mean costs O(1). Centering and
// long double keep the differences of large partial sums accurate for long series.
class PrefixSums {
 public:
  explicit PrefixSums(std::span<const double> values) : sums_(values.size() + 1, 0.0L) {
    long double total = 0.0L;
    for (double v : values) total += v;
    center_ = values.empty() ? 0.0L : total / static_cast<long double>(values.size());
    for (std::size_t i = 0; i < values.size(); ++i) {
      sums_[i + 1] = sums_[i] + (static_cast<long double>(values[i]) - center_);
      largest_magnitude_ = std::max(largest_magnitude_, std::abs(values[i]));
    }
  }
  double mean(std::size_t begin, std::size_t end) const {
    return static_cast<double>(center_ +
                               (sums_[end] - sums_[begin]) / static_cast<long double>(end - begin));
  }
  double largest_magnitude() const { return largest_magnitude_; }

 private:
  std::vector<long double> sums_;
  long double center_ = 0.0L;
  double largest_magnitude_ = 0.0;
};

struct LineFit {
  double slope = 0;
  double mean_x = 0;
  double mean_y = 0;
  double sum_squares_x = 0;  // sum (x - mean_x)^2
  double residual_sum_squares = 0;
};

LineFit fit_line(std::span<const double> x, std::span<const double> y) {
  LineFit fit;
  const double count = static_cast<double>(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    fit.mean_x += x[i] / count;
    fit.mean_y += y[i] / count;
  }
  double sum_xy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    fit.sum_squares_x += (x[i] - fit.mean_x) * (x[i] - fit.mean_x);
    sum_xy += (x[i] - fit.mean_x) * (y[i] - fit.mean_y);
  }
  fit.slope = fit.sum_squares_x > 0.0 ? sum_xy / fit.sum_squares_x : 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double residual = y[i] - fit.mean_y - fit.slope * (x[i] - fit.mean_x);
    fit.residual_sum_squares += residual * residual;
  }
  return fit;
}

double mean_of(std::span<const double> values) {
  double sum = 0.0;
  for (double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

// The three tests of the header on one channel's block means y at block strains x.
bool channel_drifts(std::span<const double> x, std::span<const double> y, double threshold,
                    double noise_floor) {
  const std::size_t blocks = y.size();
  const LineFit tail = fit_line(x.subspan(1), y.subspan(1));
  if (tail.sum_squares_x <= 0.0) return true;  // no strain progress: not steady shear
  const double noise =
      std::max(std::sqrt(tail.residual_sum_squares / static_cast<double>(blocks - 3)), noise_floor);

  const LineFit all = fit_line(x, y);
  if (std::abs(all.slope) * std::sqrt(all.sum_squares_x) > threshold * noise) return true;

  const double head_excess = y[0] - tail.mean_y;
  if (std::abs(head_excess) >
      threshold * noise * std::sqrt(1.0 + 1.0 / static_cast<double>(blocks - 1)))
    return true;

  const std::size_t first_half = blocks / 2;
  const std::size_t second_half = blocks - first_half;
  const double halves_difference = mean_of(y.first(first_half)) - mean_of(y.subspan(first_half));
  return std::abs(halves_difference) > threshold * noise *
                                           std::sqrt(1.0 / static_cast<double>(first_half) +
                                                     1.0 / static_cast<double>(second_half));
}

void validate_options(const SteadyStateOptions& options) {
  if (!std::isfinite(options.min_transient_strain) || options.min_transient_strain < 0.0)
    throw InputError("min_transient_strain", "must be a non-negative finite strain");
  if (options.blocks < 4) throw InputError("blocks", "need at least 4 blocks to test for drift");
  if (!std::isfinite(options.drift_sigma) || options.drift_sigma <= 0.0)
    throw InputError("drift_sigma", "must be a positive finite number of sigmas");
  if (options.min_samples < 4) throw InputError("min_samples", "must be at least 4");
  if (options.start_candidates < 1) throw InputError("start_candidates", "must be at least 1");
  if (!(options.max_discarded_fraction >= 0.0 && options.max_discarded_fraction <= 1.0))
    throw InputError("max_discarded_fraction", "must be in [0, 1]");
}

void validate_series(std::span<const double> strain,
                     const std::vector<std::span<const double>>& channels) {
  for (std::size_t i = 0; i < strain.size(); ++i) {
    if (!std::isfinite(strain[i]))
      throw InputError("strain", "sample " + std::to_string(i) + " is not finite");
    if (i > 0 && strain[i] < strain[i - 1])
      throw InputError("strain", "decreases at sample " + std::to_string(i));
  }
  if (channels.empty()) throw InputError("channels", "need at least one channel to test");
  for (std::size_t k = 0; k < channels.size(); ++k) {
    const std::string field = "channels[" + std::to_string(k) + "]";
    if (channels[k].size() != strain.size())
      throw InputError(field, "has " + std::to_string(channels[k].size()) +
                                  " samples, strain has " + std::to_string(strain.size()));
    for (std::size_t i = 0; i < channels[k].size(); ++i)
      if (!std::isfinite(channels[k][i]))
        throw InputError(field, "sample " + std::to_string(i) + " is not finite");
  }
}

// Sample indices of the candidate starts, evenly spaced in strain over [earliest, latest].
std::vector<std::size_t> candidate_starts(std::span<const double> strain, std::size_t earliest,
                                          std::size_t latest, std::size_t count) {
  std::vector<std::size_t> starts{earliest};
  const double from = strain[earliest];
  const double to = strain[latest];
  for (std::size_t k = 1; k < count; ++k) {
    const double target =
        from + (to - from) * static_cast<double>(k) / static_cast<double>(count - 1);
    const auto it =
        std::lower_bound(strain.begin() + static_cast<std::ptrdiff_t>(earliest),
                         strain.begin() + static_cast<std::ptrdiff_t>(latest) + 1, target);
    const auto index = static_cast<std::size_t>(it - strain.begin());
    const std::size_t clamped = std::min(index, latest);
    if (clamped > starts.back()) starts.push_back(clamped);
  }
  return starts;
}

}  // namespace

std::optional<SteadyWindow> find_steady_window(std::span<const double> strain,
                                               const std::vector<std::span<const double>>& channels,
                                               const SteadyStateOptions& options) {
  validate_options(options);
  if (strain.empty()) return std::nullopt;
  validate_series(strain, channels);

  const std::size_t n = strain.size();
  const auto after_transient =
      std::lower_bound(strain.begin(), strain.end(), strain[0] + options.min_transient_strain);
  const auto earliest = static_cast<std::size_t>(after_transient - strain.begin());
  if (earliest >= n || n - earliest < options.min_samples) return std::nullopt;
  const double latest_strain =
      strain[earliest] + options.max_discarded_fraction * (strain[n - 1] - strain[earliest]);
  const auto past_latest = std::upper_bound(after_transient, strain.end(), latest_strain);
  const std::size_t latest =
      std::min(n - options.min_samples, static_cast<std::size_t>(past_latest - strain.begin()) - 1);

  const PrefixSums strain_sums(strain);
  std::vector<PrefixSums> channel_sums;
  channel_sums.reserve(channels.size());
  for (const auto& channel : channels) channel_sums.emplace_back(channel);

  std::vector<double> block_strain;
  std::vector<double> block_value;
  std::size_t threshold_blocks = 0;  // the t threshold depends only on the block count: cache it
  double threshold = 0.0;
  for (const std::size_t start :
       candidate_starts(strain, earliest, latest, options.start_candidates)) {
    const std::size_t length = n - start;
    const std::size_t blocks = std::min(options.blocks, length);
    if (blocks != threshold_blocks) {
      threshold = student_t_equivalent_of_gaussian_sigma(options.drift_sigma,
                                                         static_cast<double>(blocks - 3));
      threshold_blocks = blocks;
    }
    auto block_begin = [&](std::size_t b) { return start + b * length / blocks; };

    block_strain.resize(blocks);
    for (std::size_t b = 0; b < blocks; ++b)
      block_strain[b] = strain_sums.mean(block_begin(b), block_begin(b + 1));

    bool steady = true;
    for (std::size_t k = 0; k < channels.size() && steady; ++k) {
      block_value.resize(blocks);
      for (std::size_t b = 0; b < blocks; ++b)
        block_value[b] = channel_sums[k].mean(block_begin(b), block_begin(b + 1));
      const double noise_floor = 1e-12 * channel_sums[k].largest_magnitude();
      steady = !channel_drifts(block_strain, block_value, threshold, noise_floor);
    }
    if (steady) return SteadyWindow{start, n, strain[start], strain[n - 1]};
  }
  return std::nullopt;
}

}  // namespace meniscus::rheology
