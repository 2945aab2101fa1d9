// The simulation's cluster rule on hand-built arrangements of three and four grains, whose
// clusters follow from the angles alone (Scheel et al. 2008: caps overlap when the half-filling
// angles add up to more than the angle between the bridges).
#include "meniscus/morphology/cluster_rule.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "meniscus/common/constants.hpp"

namespace meniscus::morphology {
namespace {

constexpr double kDegree = kPi / 180;

// Grain centres in radii; every bridge with the same half-filling angle on both grains.
struct Arrangement {
  std::vector<Eigen::Vector3d> centres;
  std::vector<BridgeRecord> bridges;
  void bridge(std::size_t i, std::size_t j, double angle_i, double angle_j, double volume = 1) {
    BridgeRecord b;
    b.grain_i = i;
    b.grain_j = j;
    b.direction_ij = (centres[j] - centres[i]).normalized();
    b.half_filling_angle_i = angle_i;
    b.half_filling_angle_j = angle_j;
    b.volume_m3 = volume;
    bridges.push_back(b);
  }
  void bridge(std::size_t i, std::size_t j, double angle) { bridge(i, j, angle, angle); }
};

std::size_t count_of(const ClassTable& table, MorphologyClass morphology) {
  return table.rows[static_cast<std::size_t>(morphology)].count;
}

const double kS3 = std::sqrt(3.0);

Arrangement right_angle_chain(double angle) {  // 0 - 1 - 2, a right angle at grain 1
  Arrangement a{{{0, 0, 0}, {2, 0, 0}, {2, 2, 0}}, {}};
  a.bridge(0, 1, angle);
  a.bridge(1, 2, angle);
  return a;
}

Arrangement triangle(double angle) {  // three touching grains, 60 degrees at each
  Arrangement a{{{0, 0, 0}, {2, 0, 0}, {1, kS3, 0}}, {}};
  a.bridge(0, 1, angle);
  a.bridge(1, 2, angle);
  a.bridge(2, 0, angle);
  return a;
}

TEST(ClusterRule, ChainOfTwoBridgesWhoseCapsStayApartIsTwoBridges) {
  const Arrangement a = right_angle_chain(40 * kDegree);  // 80 < 90 degrees
  const auto clusters = find_clusters(a.bridges);
  ASSERT_EQ(clusters.size(), 2u);
  const ClassTable table = classify_bridges(a.bridges, 3);
  EXPECT_EQ(count_of(table, MorphologyClass::bridge), 2u);
  EXPECT_DOUBLE_EQ(table.rows[0].frequency, 1.0);
  EXPECT_DOUBLE_EQ(table.merged_liquid_fraction, 0.0);
}

TEST(ClusterRule, ChainOfTwoBridgesWhoseCapsOverlapIsAnOpenTrimer) {
  const Arrangement a = right_angle_chain(46 * kDegree);  // 92 > 90 degrees
  const auto clusters = find_clusters(a.bridges);
  ASSERT_EQ(clusters.size(), 1u);
  EXPECT_EQ(clusters[0].grains, (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(clusters[0].bridges, (std::vector<std::size_t>{0, 1}));
  EXPECT_DOUBLE_EQ(clusters[0].volume_m3, 2.0);
  const ClassTable table = classify_bridges(a.bridges, 3);
  EXPECT_EQ(count_of(table, MorphologyClass::open_trimer), 1u);
  EXPECT_DOUBLE_EQ(table.merged_liquid_fraction, 1.0);
}

TEST(ClusterRule, CapsThatOnlyTouchDoNotMerge) {
  // 45 + 45 degrees against a right angle: the rule asks for more than the angle.
  const Arrangement a = right_angle_chain(45 * kDegree - 1e-12);
  EXPECT_EQ(find_clusters(a.bridges).size(), 2u);
}

TEST(ClusterRule, TriangleOfMergedBridgesIsATrimer) {
  const ClassTable table = classify_bridges(triangle(31 * kDegree).bridges, 3);  // 62 > 60
  EXPECT_EQ(count_of(table, MorphologyClass::trimer), 1u);
  EXPECT_EQ(table.morphologies, 1u);
}

TEST(ClusterRule, TriangleOfSmallBridgesIsThreeBridges) {
  const ClassTable table = classify_bridges(triangle(29 * kDegree).bridges, 3);  // 58 < 60
  EXPECT_EQ(count_of(table, MorphologyClass::bridge), 3u);
  EXPECT_DOUBLE_EQ(table.rows[0].per_bead, 1.0);
}

TEST(ClusterRule, TriangleMergedOnOneGrainOnlyIsAnOpenTrimerAndABridge) {
  // Large caps on grain 0 only: bridges 0-1 and 0-2 merge there; 1-2 stays alone.
  Arrangement a{{{0, 0, 0}, {2, 0, 0}, {1, kS3, 0}}, {}};
  a.bridge(0, 1, 35 * kDegree, 20 * kDegree, 2.0);
  a.bridge(0, 2, 35 * kDegree, 20 * kDegree, 2.0);
  a.bridge(1, 2, 20 * kDegree, 20 * kDegree, 1.0);
  const ClassTable table = classify_bridges(a.bridges, 3);
  EXPECT_EQ(count_of(table, MorphologyClass::open_trimer), 1u);
  EXPECT_EQ(count_of(table, MorphologyClass::bridge), 1u);
  EXPECT_DOUBLE_EQ(table.rows[static_cast<std::size_t>(MorphologyClass::open_trimer)].volume_m3,
                   4.0);
  EXPECT_DOUBLE_EQ(table.merged_liquid_fraction, 4.0 / 5.0);
  EXPECT_DOUBLE_EQ(table.rows[0].frequency, 0.5);
}

TEST(ClusterRule, TheOrderOfABridgesGrainsDoesNotMatter) {
  Arrangement forward = right_angle_chain(46 * kDegree);
  Arrangement reversed{forward.centres, {}};
  reversed.bridge(1, 0, 46 * kDegree);
  reversed.bridge(2, 1, 46 * kDegree);
  EXPECT_EQ(find_clusters(reversed.bridges).size(), find_clusters(forward.bridges).size());
}

TEST(ClusterRule, TwoTrianglesSharingASideAreAPentamer) {
  // 0, 1, 2 and 1, 2, 3: five bridges; 0 and 3 are 2 sqrt(3) radii apart, unbridged.
  Arrangement a{{{0, 0, 0}, {2, 0, 0}, {1, kS3, 0}, {3, kS3, 0}}, {}};
  for (const auto& [i, j] : {std::pair{0, 1}, {0, 2}, {1, 2}, {1, 3}, {2, 3}}) {
    a.bridge(static_cast<std::size_t>(i), static_cast<std::size_t>(j), 31 * kDegree);
  }
  const ClassTable table = classify_bridges(a.bridges, 4);
  EXPECT_EQ(count_of(table, MorphologyClass::pentamer), 1u);
  EXPECT_DOUBLE_EQ(table.rows[static_cast<std::size_t>(MorphologyClass::pentamer)].per_bead, 0.25);
}

TEST(ClusterRule, FourGrainsInARingAreATetramer) {
  Arrangement a{{{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}}, {}};
  for (const auto& [i, j] : {std::pair{0, 1}, {1, 2}, {2, 3}, {3, 0}}) {
    a.bridge(static_cast<std::size_t>(i), static_cast<std::size_t>(j), 46 * kDegree);
  }
  EXPECT_EQ(count_of(classify_bridges(a.bridges, 4), MorphologyClass::tetramer), 1u);
}

TEST(ClusterRule, AStarOfThreeMergedBridgesIsAnOpenTetramer) {
  // Grain 0 at the centre, bridges along +x, +y, +z: right angles between each pair.
  Arrangement a{{{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0, 0, 2}}, {}};
  a.bridge(0, 1, 46 * kDegree);
  a.bridge(0, 2, 46 * kDegree);
  a.bridge(0, 3, 46 * kDegree);
  EXPECT_EQ(count_of(classify_bridges(a.bridges, 4), MorphologyClass::open_tetramer), 1u);
}

TEST(ClusterRule, ATetrahedronOfMergedBridgesIsLarger) {
  Arrangement a{{{0, 0, 0}, {2, 0, 0}, {1, kS3, 0}, {1, kS3 / 3, 2 * std::sqrt(2.0 / 3.0)}}, {}};
  for (std::size_t i = 0; i < 4; ++i) {
    for (std::size_t j = i + 1; j < 4; ++j) a.bridge(i, j, 31 * kDegree);
  }
  const ClassTable table = classify_bridges(a.bridges, 4);
  EXPECT_EQ(count_of(table, MorphologyClass::larger), 1u);
  const ClassRow& larger = table.rows[static_cast<std::size_t>(MorphologyClass::larger)];
  EXPECT_DOUBLE_EQ(larger.beads, 4);
  EXPECT_DOUBLE_EQ(larger.contacts, 6);
}

TEST(ClusterRule, FourGrainsInAChainMergedAtOneEndAreAnOpenTrimerAndABridge) {
  // 0 - 1 - 2 - 3 with right angles at 1 and 2; caps large on grain 1 only.
  Arrangement a{{{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {4, 2, 0}}, {}};
  a.bridge(0, 1, 20 * kDegree, 50 * kDegree);
  a.bridge(1, 2, 50 * kDegree, 20 * kDegree);
  a.bridge(2, 3, 20 * kDegree, 20 * kDegree);
  const ClassTable table = classify_bridges(a.bridges, 4);
  EXPECT_EQ(count_of(table, MorphologyClass::open_trimer), 1u);
  EXPECT_EQ(count_of(table, MorphologyClass::bridge), 1u);
  EXPECT_EQ(table.morphologies, 2u);
}

TEST(ClusterRule, NoBridgesNoClusters) {
  EXPECT_TRUE(find_clusters({}).empty());
  EXPECT_EQ(classify_bridges({}, 10).morphologies, 0u);
}

}  // namespace
}  // namespace meniscus::morphology
