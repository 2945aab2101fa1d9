// The pair loop's screen (core/dem/src/pair_screen.hpp) against ShearBox::minimum_image, which it
// replaces in the pair loop: every separation has the same bits and every pair the same verdict
// (touching or not), with the sliding boundary at several offsets, grains across every face, and
// grains outside the cell by more than a period (the screen's exact fallback). Then the split: the
// interacting and the idle pairs, each in pair order, together every pair once.
#include "pair_screen.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "meniscus/dem/neighbor_list.hpp"

namespace meniscus::dem {
namespace {

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

struct Scene {
  Particles grains;
  ShearBox box;
  PairList list;
};

// n grains of radius 0.5-1 in a 10 x 8 x 6 cell; `outside` of them placed up to 2.6 periods
// out of it in x (as unwrapped positions would be), the list of every pair within 3.
Scene random_scene(std::size_t n, double shear_offset, std::size_t outside, unsigned seed) {
  Scene s;
  s.box.length = {10, 8, 6};
  s.box.shear_offset = shear_offset;
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  for (std::size_t a = 0; a < n; ++a) {
    s.grains.position.emplace_back(10 * unit(random), 8 * unit(random), 6 * unit(random));
    s.grains.radius.push_back(0.5 + 0.5 * unit(random));
  }
  s.list = build_pair_list_brute_force(s.grains.position, s.box, 3.0);
  for (std::size_t a = 0; a < outside; ++a)
    s.grains.position[a].x() += (a % 2 ? 26.0 : -26.0) * unit(random);
  return s;
}

// Screens every block of rows [0, n) as the pair loop does: blocks of at most kCapacity pairs.
template <class Check>
void screen_all(const Scene& s, Check&& check) {
  PairScreen screen;
  std::uint32_t row = 0;
  const std::uint32_t last = s.list.row_start.back();
  for (std::uint32_t first = 0; first < last; first += PairScreen::kCapacity) {
    while (s.list.row_start[row + 1] <= first) ++row;
    screen.measure(s.list, s.grains, s.box, first,
                   std::min<std::uint32_t>(first + PairScreen::kCapacity, last), row);
    check(screen);
  }
}

void expect_as_minimum_image(const Scene& s) {
  std::size_t seen = 0, touching = 0;
  screen_all(s, [&](const PairScreen& screen) {
    for (std::size_t q = 0; q < screen.size; ++q) {
      const std::uint32_t k = screen.first_pair + static_cast<std::uint32_t>(q);
      const std::uint32_t i = screen.row[q], j = s.list.neighbor[k];
      ASSERT_GE(k, s.list.row_start[i]);
      ASSERT_LT(k, s.list.row_start[i + 1]);
      const Vec3 d = s.box.minimum_image(s.grains.position[i] - s.grains.position[j]);
      for (int c = 0; c < 3; ++c)
        EXPECT_TRUE(same_bits(d[c], screen.separation(q)[c]))
            << "pair " << k << " component " << c << ": " << d[c] << " vs "
            << screen.separation(q)[c];
      const double contact = s.grains.radius[i] + s.grains.radius[j];
      EXPECT_EQ(d.squaredNorm() < contact * contact, screen.touching[q]) << "pair " << k;
      touching += screen.touching[q];
      ++seen;
    }
  });
  EXPECT_EQ(seen, s.list.pairs());
  // The scene is dense enough that both verdicts are exercised.
  EXPECT_GT(touching, 0u);
  EXPECT_LT(touching, seen);
}

TEST(PairScreen, SeparationsAndVerdictsAreThoseOfMinimumImage) {
  for (const double offset : {0.0, 2.5, 7.75, 9.999}) {
    SCOPED_TRACE(offset);
    expect_as_minimum_image(random_scene(400, offset, 0, 7));
  }
}

TEST(PairScreen, GrainsFarOutsideTheCellTakeTheExactPath) {
  const Scene s = random_scene(400, 3.25, 40, 11);
  // Some listed pair is more than 2.5 periods apart in x: beyond the screen's two steps.
  bool beyond_two_periods = false;
  for (std::uint32_t i = 0; i + 1 < s.list.row_start.size(); ++i)
    for (std::uint32_t k = s.list.row_start[i]; k < s.list.row_start[i + 1]; ++k)
      beyond_two_periods =
          beyond_two_periods ||
          std::abs(s.grains.position[i].x() - s.grains.position[s.list.neighbor[k]].x()) > 25.0;
  ASSERT_TRUE(beyond_two_periods);
  expect_as_minimum_image(s);
}

TEST(PairScreen, SplitKeepsPairOrderAndEveryPairOnce) {
  const Scene s = random_scene(300, 1.5, 0, 3);
  // A pair "held" when its index is a multiple of 5 (as a bridge would hold it, touching or not).
  const auto held = [](std::uint32_t k) { return k % 5 == 0; };
  enum Side { kTouching, kHeld, kIdle };
  std::size_t counts[3] = {0, 0, 0};
  screen_all(s, [&](const PairScreen& screen_in) {
    PairScreen screen = screen_in;
    screen.split(held);
    ASSERT_EQ(screen.touching_count + screen.held_count + screen.idle_count, screen.size);
    std::vector<int> seen(screen.size, 0);
    // One side of the split: ascending positions, each with the verdict `side`.
    const auto check_side = [&](const auto& positions, std::size_t count, Side side) {
      for (std::size_t n = 0; n < count; ++n) {
        const std::size_t q = positions[n];
        if (n > 0) {
          EXPECT_LT(positions[n - 1], q);
        }
        const Side verdict =
            screen.touching[q]
                ? kTouching
                : (held(screen.first_pair + static_cast<std::uint32_t>(q)) ? kHeld : kIdle);
        EXPECT_EQ(verdict, side) << "position " << q;
        ++seen[q];
        ++counts[side];
      }
    };
    check_side(screen.touching_at, screen.touching_count, kTouching);
    check_side(screen.held_at, screen.held_count, kHeld);
    check_side(screen.idle_at, screen.idle_count, kIdle);
    for (std::size_t q = 0; q < screen.size; ++q) EXPECT_EQ(seen[q], 1) << "position " << q;

    // Without a held test (a law without bridges), no pair is held.
    PairScreen dry = screen_in;
    dry.split();
    EXPECT_EQ(dry.held_count, 0u);
    EXPECT_EQ(dry.touching_count, screen.touching_count);
    EXPECT_EQ(dry.idle_count, screen.held_count + screen.idle_count);
  });
  // Each side was met.
  for (const std::size_t count : counts) EXPECT_GT(count, 0u);
}

}  // namespace
}  // namespace meniscus::dem
