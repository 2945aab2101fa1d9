#pragma once
// Steady state of a sheared granular sample, for experiments and simulations alike
// (physics.md section 5): drop the transient, then report block-averaged statistics.
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace meniscus::rheology {

struct Statistic {
  double mean = 0;
  double standard_error = 0;
  double standard_deviation = 0;
  std::size_t count = 0;
  std::size_t blocks_used = 0;  // number of block means behind standard_error
};

// Mean with the standard error from block means (blocks of consecutive samples, to account for
// correlation) and the plain standard deviation.
//
// The series is cut into `blocks` runs of consecutive samples whose lengths differ by at most one;
// standard_error = (standard deviation of the block means) / sqrt(blocks). When blocks are longer
// than the correlation length the block means are independent and this is the error of the mean;
// for white noise it equals sigma / sqrt(n) on average. The mean is that of all samples,
// standard_deviation the sample one (n - 1). With fewer samples than blocks every sample is its
// own block (the naive error). A single sample has no spread: standard_deviation and
// standard_error are then NaN.
// Throws InputError for an empty series, a non-finite sample or fewer than 2 blocks.
Statistic block_statistic(std::span<const double> values, std::size_t blocks = 10);

struct SteadyStateOptions {
  double min_transient_strain = 1.0;
  std::size_t blocks = 10;
  double drift_sigma = 2.0;
  std::size_t min_samples = 20;
  std::size_t start_candidates = 40;  // candidate start points tried, evenly spaced in strain
  // Latest start tried, as a fraction of the strain past min_transient_strain: a drift still on
  // half-way through the run is not a steady state, and a short tail window lacks the power to
  // see it. 1 allows any window that keeps min_samples samples.
  double max_discarded_fraction = 0.5;
};

struct SteadyWindow {
  std::size_t first = 0;
  std::size_t last = 0; /* samples [first, last) */
  double from_strain = 0;
  double to_strain = 0;
};

// Drops the transient: the first window (at least min_transient_strain of strain after strain[0])
// until every channel stops drifting; returns nullopt when no steady window with min_samples
// remains.
//
// Drift criterion. Candidate starts s are `start_candidates` points evenly spaced in strain from
// the first sample at strain[0] + min_transient_strain (gamma_min) to the latest start, which
// leaves min_samples samples and lies at most max_discarded_fraction of the remaining strain
// span past gamma_min. The earliest candidate that passes is returned, with the window [s, end).
// For a candidate, each channel's window is cut into B = min(blocks, samples) blocks with means
// y_0..y_{B-1} at mean strains x_0..x_{B-1}. The noise of one block mean, sigma_b, is the scatter
// of y_1..y_{B-1} about their own least-squares line (B - 3 degrees of freedom): the first block,
// where a decaying transient concentrates, is left out so that it cannot hide itself by inflating
// the noise, and the line keeps a slow drift from doing the same. The window is drifting when any
// of these exceeds the threshold t*, the Student-t value with the same two-sided tail as
// drift_sigma Gaussian sigmas at B - 3 degrees of freedom (2 sigma, B = 10: t* = 2.43):
//   trend:  |slope of the line through all B blocks| * sqrt(sum (x_b - mean x)^2) / sigma_b;
//   head:   |y_0 - mean(y_1..y_{B-1})| / (sigma_b sqrt(1 + 1 / (B - 1)));
//   halves: |mean of the first B/2 blocks - mean of the rest| / (sigma_b sqrt(1/h_1 + 1/h_2)).
// A window over which the strain does not advance is not steady shear and is rejected.
// Caveats, by design: each test fires on pure noise with probability ~ 2 * Phi(-drift_sigma)
// (4.6 % at 2 sigma), so a series that is steady from the start may begin one or a few candidates
// after the minimum; blocks shorter than the correlation strain make block means correlated and
// the detector then errs towards "drifting" (a later start, or nullopt).
//
// Strain must be non-decreasing and finite, and every channel as long as it.
// Returns nullopt for an empty series, or when fewer than min_samples samples lie past the
// minimum transient, or when no candidate passes (in particular for a drift that lasts the run).
// Throws InputError naming the channel ("channels[k]") for a NaN/infinite sample or a length
// mismatch, "strain" for a bad strain series, and the option's name for a bad option (blocks >= 4,
// min_samples >= 4, drift_sigma > 0, min_transient_strain >= 0, start_candidates >= 1,
// max_discarded_fraction in [0, 1]).
std::optional<SteadyWindow> find_steady_window(std::span<const double> strain,
                                               const std::vector<std::span<const double>>& channels,
                                               const SteadyStateOptions& options = {});

// block_statistic of one channel over a steady window.
Statistic window_statistic(std::span<const double> values, const SteadyWindow& window,
                           std::size_t blocks = 10);

struct SteadyState {
  SteadyWindow window;
  std::vector<Statistic> channels;  // in the order of the channels given
};

// The whole recipe of physics.md section 5: find_steady_window, then the block statistic
// (options.blocks blocks) of every channel over that window. nullopt when there is no window.
std::optional<SteadyState> analyse_steady_state(
    std::span<const double> strain, const std::vector<std::span<const double>>& channels,
    const SteadyStateOptions& options = {});

}  // namespace meniscus::rheology
