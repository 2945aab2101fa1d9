// The synthetic annular log: 7 intervals, every annular-cell channel present, values in SI.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "meniscus/acquisition/annular_channels.hpp"
#include "meniscus/acquisition/parse.hpp"
#include "test_support.hpp"

namespace acquisition = meniscus::acquisition;
using acquisition::Channel;
using namespace acquisition_test;

namespace {

const acquisition::Export& annular() {
  static const acquisition::Export parsed =
      acquisition::parse_export(read_data("annular-ps500-eps0.03.csv"), "annular.csv");
  return parsed;
}

double mean_of_second_half(const std::vector<double>& values) {
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t i = values.size() / 2; i < values.size(); ++i) {
    sum += values[i];
    ++n;
  }
  return sum / static_cast<double>(n);
}

}  // namespace

TEST(AnnularLog, SevenIntervalsWithAllChannelsInSi) {
  const auto& parsed = annular();
  EXPECT_EQ(parsed.format, acquisition::Format::rheocompass);
  EXPECT_EQ(parsed.encoding, acquisition::Encoding::utf16le);
  ASSERT_EQ(parsed.blocks.size(), 7u);
  const AnnularLog log = read_annular_log();
  ASSERT_EQ(log.intervals.size(), 7u);
  for (std::size_t b = 0; b < 7; ++b) {
    const auto& block = parsed.blocks[b];
    EXPECT_EQ(block.interval, static_cast<int>(b + 1));
    EXPECT_EQ(block.points.size(), log.intervals[b].rows.size());
    const std::pair<Channel, const char*> expected[] = {{Channel::time, "s"},
                                                        {Channel::torque, "N m"},
                                                        {Channel::normal_force, "N"},
                                                        {Channel::gap, "m"},
                                                        {Channel::rotation_speed, "rad/s"},
                                                        {Channel::deflection_angle, "rad"}};
    for (const auto& [channel, si] : expected) {
      ASSERT_TRUE(block.has(channel)) << acquisition::to_string(channel);
      EXPECT_EQ(block.columns[*block.find(channel)].si_unit, si);
    }
    EXPECT_TRUE(block.has(Channel::status));
  }
  const auto report = acquisition::required_annular_channels(parsed);
  EXPECT_TRUE(report.usable());
  EXPECT_EQ(report.summary("annular.csv"), "");
  EXPECT_NO_THROW(acquisition::require_annular_channels(parsed));
}

TEST(AnnularLog, FirstRowConvertedFromItsUnits) {
  const auto& block = annular().blocks[0];
  // "1  0.5  4.24057  2.94622  9.678907  0.5  0.02617994  Dy_auto" in s, mN·m, N, mm, 1/min, rad
  const auto& p = block.points[0];
  EXPECT_EQ(p.line, 11u);
  EXPECT_EQ(p.number, 1);
  EXPECT_DOUBLE_EQ(p.values[*block.find(Channel::time)], 0.5);
  EXPECT_DOUBLE_EQ(p.values[*block.find(Channel::torque)], 4.24057e-3);
  EXPECT_DOUBLE_EQ(p.values[*block.find(Channel::normal_force)], 2.94622);
  EXPECT_DOUBLE_EQ(p.values[*block.find(Channel::gap)], 9.678907e-3);
  EXPECT_DOUBLE_EQ(p.values[*block.find(Channel::rotation_speed)], 0.5 * 2 * std::numbers::pi / 60);
  EXPECT_DOUBLE_EQ(p.values[*block.find(Channel::deflection_angle)], 0.02617994);
}

TEST(AnnularLog, InvalidPointsAreFlaggedNotDropped) {
  const auto& block = annular().blocks[0];
  EXPECT_EQ(block.invalid_points, 3u);
  const auto& p = block.points[50];  // "51  (invalid)" on line 61
  EXPECT_EQ(p.line, 61u);
  EXPECT_EQ(p.number, 51);
  EXPECT_TRUE(p.marked_invalid);
  EXPECT_EQ(p.quality, "invalid");
  EXPECT_EQ(p.status, "Dy_auto");
}

TEST(AnnularLog, SteadyTorqueAndGapNearTheTruth) {
  // The truth file's steady torque and gap, against the mean of each interval's second half:
  // a check that units were converted, not a steady-state analysis.
  const double truth_torque[] = {0.030548923947698224, 0.030760020425991328, 0.03122312776505096,
                                 0.032062429164519984, 0.033898401531611576, 0.0371969150299337,
                                 0.04339621198206113};
  const double truth_gap[] = {0.009801813999825323, 0.00980272960796692,  0.009805934236464656,
                              0.009815090317885964, 0.009847136602857397, 0.009938697417064813,
                              0.010213379859682507};
  const double rpm[] = {0.5, 1.5, 5, 15, 50, 150, 450};
  for (std::size_t b = 0; b < 7; ++b) {
    const auto& block = annular().blocks[b];
    EXPECT_NEAR(mean_of_second_half(block.values(Channel::torque)), truth_torque[b],
                0.03 * truth_torque[b]);
    EXPECT_NEAR(mean_of_second_half(block.values(Channel::gap)), truth_gap[b], 0.01 * truth_gap[b]);
    EXPECT_NEAR(mean_of_second_half(block.values(Channel::rotation_speed)),
                rpm[b] * 2 * std::numbers::pi / 60, 1e-9);
  }
}
