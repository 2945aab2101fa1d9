// find_steady_window on series with a known generating law: exponential transients, white and
// AR(1) noise, persistent drifts, steps; and the edge cases of its contract.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "meniscus/common/error.hpp"
#include "meniscus/rheology/steady_state.hpp"
#include "support/input_error.hpp"

namespace meniscus::rheology {
namespace {

// Strain 0, 0.01, ..., 19.99 (2000 samples, like a simulation sampled every 0.01 of strain).
constexpr std::size_t kSamples = 2000;
constexpr double kStrainStep = 0.01;
constexpr double kNoise = 0.01;  // sd of one sample

std::vector<double> uniform_strain(std::size_t samples = kSamples) {
  std::vector<double> strain(samples);
  for (std::size_t i = 0; i < samples; ++i) strain[i] = kStrainStep * static_cast<double>(i);
  return strain;
}

// law(strain) + white Gaussian noise of sd kNoise.
std::vector<double> noisy(const std::vector<double>& strain,
                          const std::function<double(double)>& law, std::mt19937_64& rng,
                          double noise_sd = kNoise) {
  std::normal_distribution<double> noise(0.0, noise_sd);
  std::vector<double> values(strain.size());
  for (std::size_t i = 0; i < strain.size(); ++i) values[i] = law(strain[i]) + noise(rng);
  return values;
}

// mu(gamma) = 0.3 + A exp(-gamma / gamma_0): a friction overshoot relaxing to its steady value.
constexpr double kSteadyMu = 0.3;
constexpr double kOvershoot = 0.5;
constexpr double kRelaxationStrain = 0.5;
double relaxing_friction(double strain) {
  return kSteadyMu + kOvershoot * std::exp(-strain / kRelaxationStrain);
}
// phi(gamma) rising from a loose start to 0.6 with the same relaxation strain.
double compacting_fraction(double strain) {
  return 0.6 - 0.05 * std::exp(-strain / kRelaxationStrain);
}

using test_support::field_of_error;

// A relaxing friction and a compacting solid fraction, with noise (seed 42), on the uniform strain.
struct Transient {
  std::vector<double> strain, mu, phi;
};
Transient noisy_transient() {
  Transient run;
  run.strain = uniform_strain();
  std::mt19937_64 rng(42);
  run.mu = noisy(run.strain, relaxing_friction, rng);
  run.phi = noisy(run.strain, compacting_fraction, rng, 0.1 * kNoise);
  return run;
}

TEST(SteadyWindow, ExponentialTransientIsDroppedUntilItIsWithinNoise) {
  // The transient A exp(-gamma/gamma_0) falls below 2 sigma of one sample at
  // gamma_0 ln(A / (2 sigma)) = 1.61 and below the noise of a block mean (sigma / sqrt(180)) near
  // 3.4; the window must start after the former, at >= strain 1, and long before strain 6, where
  // the transient is 1e-3 sigma (a start beyond would mean a chain of false alarms).
  const auto [strain, mu, phi] = noisy_transient();
  const auto window = find_steady_window(strain, {mu, phi});
  ASSERT_TRUE(window.has_value());
  EXPECT_GE(window->from_strain, 1.0);
  EXPECT_LE(kOvershoot * std::exp(-window->from_strain / kRelaxationStrain), 2.0 * kNoise);
  EXPECT_LT(window->from_strain, 6.0);
  EXPECT_EQ(window->last, kSamples);
  EXPECT_DOUBLE_EQ(window->from_strain, strain[window->first]);
  EXPECT_DOUBLE_EQ(window->to_strain, strain.back());
  // The steady mean is the generating one within 3 standard errors.
  const Statistic steady_mu = window_statistic(mu, *window);
  EXPECT_NEAR(steady_mu.mean, kSteadyMu, 3.0 * steady_mu.standard_error);
}

TEST(SteadyWindow, ExponentialTransientOverManySeeds) {
  // 100 independent series: every start leaves a transient below 2 sigma, and the median start
  // lies between that point (1.61) and 3.5 (measured distribution: median ~2.3, 95 % below 4).
  const auto strain = uniform_strain();
  std::vector<double> starts;
  for (std::uint64_t seed = 0; seed < 100; ++seed) {
    std::mt19937_64 rng(1000 + seed);
    const auto mu = noisy(strain, relaxing_friction, rng);
    const auto window = find_steady_window(strain, {mu});
    ASSERT_TRUE(window.has_value()) << "seed " << seed;
    EXPECT_LE(kOvershoot * std::exp(-window->from_strain / kRelaxationStrain), 2.0 * kNoise)
        << "seed " << seed;
    starts.push_back(window->from_strain);
  }
  std::nth_element(starts.begin(), starts.begin() + 50, starts.end());
  EXPECT_GT(starts[50], 1.61);
  EXPECT_LT(starts[50], 3.5);
}

TEST(SteadyWindow, SteadySeriesStartsAtTheMinimumTransientStrain) {
  // Pure white noise: steady from the start, so the window should begin at the first candidate,
  // the sample at strain 1. Each of the three tests fires on noise with ~4.6 % probability; the
  // measured rate of any rejection is ~9 %, so of 100 seeds at least 80 must start at strain 1
  // (binomial: 91 +- 3) and none may be lost.
  const auto strain = uniform_strain();
  int at_minimum = 0;
  for (std::uint64_t seed = 0; seed < 100; ++seed) {
    std::mt19937_64 rng(5000 + seed);
    const auto mu = noisy(
        strain, [](double) { return kSteadyMu; }, rng);
    const auto window = find_steady_window(strain, {mu});
    ASSERT_TRUE(window.has_value()) << "seed " << seed;
    EXPECT_GE(window->from_strain, 1.0 - 1e-12);
    if (window->first == 100) ++at_minimum;
  }
  EXPECT_GE(at_minimum, 80);
}

TEST(SteadyWindow, CorrelatedSteadySeriesIsNotMistakenForDrift) {
  // AR(1) noise, rho = 0.9 (correlation ~10 samples = 0.1 strain, blocks are ~190 samples):
  // block means are nearly independent, so the false-alarm rate stays that of white noise.
  const auto strain = uniform_strain();
  int at_minimum = 0;
  for (std::uint64_t seed = 0; seed < 100; ++seed) {
    std::mt19937_64 rng(7000 + seed);
    std::normal_distribution<double> innovation(0.0, kNoise);
    std::vector<double> mu(kSamples);
    double x = 0.0;
    for (double& v : mu) {
      x = 0.9 * x + innovation(rng);
      v = kSteadyMu + x;
    }
    const auto window = find_steady_window(strain, {mu});
    ASSERT_TRUE(window.has_value()) << "seed " << seed;
    if (window->first == 100) ++at_minimum;
  }
  EXPECT_GE(at_minimum, 80);
}

TEST(SteadyWindow, PersistentDriftHasNoSteadyWindow) {
  // A creep of 0.001 per unit strain (2 sample sigmas over the run, but ~9 sigma of the trend
  // over half the run) never stops: no steady window, for every seed tried.
  const auto strain = uniform_strain();
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    std::mt19937_64 rng(9000 + seed);
    const auto mu = noisy(
        strain, [](double g) { return kSteadyMu + 0.001 * g; }, rng);
    EXPECT_FALSE(find_steady_window(strain, {mu}).has_value()) << "seed " << seed;
  }
  // Noiseless: an exact ramp is drifting, a constant is steady from the first candidate.
  std::vector<double> ramp(kSamples);
  std::vector<double> constant(kSamples, 0.25);
  for (std::size_t i = 0; i < kSamples; ++i) ramp[i] = 1e-6 * static_cast<double>(i);
  EXPECT_FALSE(find_steady_window(strain, {ramp}).has_value());
  const auto window = find_steady_window(strain, {constant});
  ASSERT_TRUE(window.has_value());
  EXPECT_EQ(window->first, 100u);
}

TEST(SteadyWindow, StepChangeIsLeftOutOfTheWindow) {
  // The mean jumps by 3 sigma at strain 5 (a change of state): the window must start after it
  // (within half a block of ~1.5 strain) and average to the new value within 3 SE.
  const auto strain = uniform_strain();
  std::mt19937_64 rng(11);
  const auto mu = noisy(
      strain, [](double g) { return g < 5.0 ? 0.33 : kSteadyMu; }, rng);
  const auto window = find_steady_window(strain, {mu});
  ASSERT_TRUE(window.has_value());
  EXPECT_GE(window->from_strain, 4.25);
  const Statistic steady = window_statistic(mu, *window);
  EXPECT_NEAR(steady.mean, kSteadyMu, 3.0 * steady.standard_error);
}

TEST(SteadyWindow, EveryChannelMustBeSteady) {
  // The start with two channels can only be later than with either alone: a candidate passes
  // only when every channel passes.
  const auto strain = uniform_strain();
  std::mt19937_64 rng(3);
  const auto mu = noisy(
      strain, [](double) { return kSteadyMu; }, rng);
  const auto phi = noisy(
      strain, [](double g) { return 0.6 - 0.05 * std::exp(-g); }, rng, 1e-3);
  const auto mu_only = find_steady_window(strain, {mu});
  const auto phi_only = find_steady_window(strain, {phi});
  const auto both = find_steady_window(strain, {mu, phi});
  ASSERT_TRUE(mu_only && phi_only && both);
  EXPECT_GE(both->first, std::max(mu_only->first, phi_only->first));
  // phi's transient (0.05 e^-gamma, noise 1e-3) falls below 2 sigma at ln(25) = 3.2.
  EXPECT_GE(both->from_strain, 3.2);
}

TEST(SteadyWindow, NonUniformStrainSampling) {
  // Samples at random strain increments (mean 0.01): the criterion works in strain, not index.
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> increment(0.002, 0.018);
  std::vector<double> strain(kSamples);
  for (std::size_t i = 1; i < kSamples; ++i) strain[i] = strain[i - 1] + increment(rng);
  const auto mu = noisy(strain, relaxing_friction, rng);
  const auto window = find_steady_window(strain, {mu});
  ASSERT_TRUE(window.has_value());
  EXPECT_GE(window->from_strain, 1.0);
  EXPECT_LE(kOvershoot * std::exp(-window->from_strain / kRelaxationStrain), 2.0 * kNoise);
}

TEST(SteadyWindow, AnalyseSteadyStateAveragesEveryChannelOverTheWindow) {
  const auto [strain, mu, phi] = noisy_transient();
  const auto state = analyse_steady_state(strain, {mu, phi});
  const auto window = find_steady_window(strain, {mu, phi});
  ASSERT_TRUE(state && window);
  EXPECT_EQ(state->window.first, window->first);
  ASSERT_EQ(state->channels.size(), 2u);
  const Statistic phi_direct = window_statistic(phi, *window);
  EXPECT_DOUBLE_EQ(state->channels[1].mean, phi_direct.mean);
  EXPECT_DOUBLE_EQ(state->channels[1].standard_error, phi_direct.standard_error);
  // Generating steady values within 3 standard errors; the sample sd is the noise sd within
  // 3 / sqrt(2 n).
  EXPECT_NEAR(state->channels[0].mean, kSteadyMu, 3.0 * state->channels[0].standard_error);
  EXPECT_NEAR(state->channels[1].mean, 0.6, 3.0 * state->channels[1].standard_error);
  EXPECT_NEAR(state->channels[0].standard_deviation, kNoise,
              3.0 * kNoise / std::sqrt(2.0 * static_cast<double>(state->channels[0].count)));
  // No window, no state.
  std::vector<double> ramp(kSamples);
  for (std::size_t i = 0; i < kSamples; ++i) ramp[i] = 1e-6 * static_cast<double>(i);
  EXPECT_FALSE(analyse_steady_state(strain, {ramp}).has_value());
}

TEST(SteadyWindow, TooLittleDataGivesNoWindow) {
  EXPECT_FALSE(find_steady_window({}, {}).has_value());
  // 15 samples < min_samples = 20.
  const auto short_strain = uniform_strain(15);
  const std::vector<double> short_values(15, 1.0);
  EXPECT_FALSE(find_steady_window(short_strain, {short_values}).has_value());
  // Strain up to 0.99 never reaches the minimum transient strain of 1.
  const auto strain = uniform_strain(100);
  const std::vector<double> values(100, 1.0);
  EXPECT_FALSE(find_steady_window(strain, {values}).has_value());
  // ... but with a minimum of 0.5 it does (50 samples remain).
  const auto window = find_steady_window(strain, {values}, {.min_transient_strain = 0.5});
  ASSERT_TRUE(window.has_value());
  EXPECT_NEAR(window->from_strain, 0.5, 1e-12);
}

TEST(SteadyWindow, FewerSamplesThanBlocksStillTests) {
  // 8 samples past the transient with blocks = 10 and min_samples = 4: one sample per block.
  const auto strain = uniform_strain(108);
  const std::vector<double> values(108, 1.0);
  const auto window =
      find_steady_window(strain, {values}, {.min_transient_strain = 1.0, .min_samples = 4});
  ASSERT_TRUE(window.has_value());
  EXPECT_EQ(window->first, 100u);
}

TEST(SteadyWindow, NonFiniteSamplesNameTheChannel) {
  const auto strain = uniform_strain(100);
  std::vector<double> good(100, 1.0);
  std::vector<double> bad(100, 1.0);
  bad[37] = std::nan("");
  EXPECT_EQ(field_of_error([&] { find_steady_window(strain, {good, bad}); }), "channels[1]");
  bad[37] = INFINITY;
  EXPECT_EQ(field_of_error([&] { find_steady_window(strain, {bad}); }), "channels[0]");
  std::vector<double> bad_strain = strain;
  bad_strain[3] = std::nan("");
  EXPECT_EQ(field_of_error([&] { find_steady_window(bad_strain, {good}); }), "strain");
}

TEST(SteadyWindow, RejectsInconsistentInput) {
  const auto strain = uniform_strain(100);
  const std::vector<double> good(100, 1.0);
  const std::vector<double> shorter(99, 1.0);
  EXPECT_EQ(field_of_error([&] { find_steady_window(strain, {good, shorter}); }), "channels[1]");
  EXPECT_EQ(field_of_error([&] { find_steady_window(strain, {}); }), "channels");
  std::vector<double> decreasing = strain;
  decreasing[50] = 0.1;
  EXPECT_EQ(field_of_error([&] { find_steady_window(decreasing, {good}); }), "strain");
}

TEST(SteadyWindow, RejectsBadOptions) {
  const auto strain = uniform_strain(100);
  const std::vector<double> values(100, 1.0);
  auto with = [&](SteadyStateOptions options) {
    return field_of_error([&] { find_steady_window(strain, {values}, options); });
  };
  EXPECT_EQ(with({.blocks = 3}), "blocks");
  EXPECT_EQ(with({.drift_sigma = 0.0}), "drift_sigma");
  EXPECT_EQ(with({.min_transient_strain = -1.0}), "min_transient_strain");
  EXPECT_EQ(with({.min_samples = 3}), "min_samples");
  EXPECT_EQ(with({.start_candidates = 0}), "start_candidates");
  EXPECT_EQ(with({.max_discarded_fraction = 1.5}), "max_discarded_fraction");
  // Options are checked even for empty input.
  EXPECT_EQ(field_of_error([&] { find_steady_window({}, {}, {.blocks = 1}); }), "blocks");
}

}  // namespace
}  // namespace meniscus::rheology
