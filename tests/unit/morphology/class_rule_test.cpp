// The class rule: names by grains and bridges, and the table's counts, frequencies and volumes.
#include "meniscus/morphology/class_rule.hpp"

#include <gtest/gtest.h>

#include "meniscus/morphology/class_table.hpp"

namespace meniscus::morphology {
namespace {

// The seed paper's classes, the in-between ones, and bodies that are no morphology.
TEST(ClassRule, ClassesByGrainsAndBridges) {
  struct Case {
    std::size_t grains, bridges;
    std::optional<MorphologyClass> expected;
  };
  const Case cases[] = {
      {2, 1, MorphologyClass::bridge},
      {3, 3, MorphologyClass::trimer},
      {4, 5, MorphologyClass::pentamer},
      {5, 7, MorphologyClass::larger},
      {4, 6, MorphologyClass::larger},
      {12, 20, MorphologyClass::larger},
      {3, 2, MorphologyClass::open_trimer},
      {4, 3, MorphologyClass::open_tetramer},
      {4, 4, MorphologyClass::tetramer},
      {3, 1, MorphologyClass::irregular},
      {5, 2, MorphologyClass::irregular},
      {0, 0, std::nullopt},
      {1, 0, std::nullopt},
      {2, 0, std::nullopt},
  };
  for (const Case& c : cases) {
    EXPECT_EQ(classify(c.grains, c.bridges), c.expected) << c.grains << " grains, " << c.bridges;
  }
}

TEST(ClassRule, PublicNamesAndShapes) {
  const char* names[] = {"bridge",   "open_trimer", "trimer", "open_tetramer",
                         "tetramer", "pentamer",    "larger", "irregular"};
  for (std::size_t k = 0; k < kMorphologyClasses.size(); ++k) {
    EXPECT_EQ(name(kMorphologyClasses[k]), names[k]);
    if (const auto shape = shape_of(kMorphologyClasses[k])) {
      EXPECT_EQ(classify(shape->grains, shape->bridges), kMorphologyClasses[k]);
    }
  }
  EXPECT_FALSE(shape_of(MorphologyClass::larger));
}

TEST(ClassTable, CountsFrequenciesVolumesAndTheMergedFraction) {
  const std::vector<LiquidBody> bodies = {{2, 1, 1.0}, {2, 1, 1.0}, {3, 3, 4.0},
                                          {5, 7, 2.0}, {6, 9, 4.0}, {1, 0, 0.5}};
  const ClassTable table = tabulate(bodies, 20);
  EXPECT_EQ(table.morphologies, 5u);
  EXPECT_EQ(table.unattached, 1u);
  EXPECT_DOUBLE_EQ(table.unattached_volume_m3, 0.5);
  EXPECT_DOUBLE_EQ(table.liquid_volume_m3, 12.5);
  EXPECT_DOUBLE_EQ(table.merged_liquid_fraction, 10.0 / 12.5);
  ASSERT_EQ(table.rows.size(), kMorphologyClasses.size());
  const ClassRow& bridge = table.rows[static_cast<std::size_t>(MorphologyClass::bridge)];
  EXPECT_EQ(bridge.count, 2u);
  EXPECT_DOUBLE_EQ(bridge.frequency, 0.4);
  EXPECT_DOUBLE_EQ(bridge.volume_m3, 2.0);
  EXPECT_DOUBLE_EQ(bridge.per_bead, 0.1);
  EXPECT_DOUBLE_EQ(bridge.beads, 2);
  EXPECT_DOUBLE_EQ(bridge.contacts, 1);
  const ClassRow& larger = table.rows[static_cast<std::size_t>(MorphologyClass::larger)];
  EXPECT_EQ(larger.count, 2u);
  EXPECT_DOUBLE_EQ(larger.beads, 5.5);  // the mean over its bodies
  EXPECT_DOUBLE_EQ(larger.contacts, 8);
  const ClassRow& pentamer = table.rows[static_cast<std::size_t>(MorphologyClass::pentamer)];
  EXPECT_EQ(pentamer.count, 0u);
  EXPECT_DOUBLE_EQ(pentamer.frequency, 0);
  EXPECT_DOUBLE_EQ(pentamer.beads, 4);
}

TEST(ClassTable, NoLiquidIsNoFractionAndNoFrequency) {
  const ClassTable table = tabulate({}, 0);
  EXPECT_EQ(table.morphologies, 0u);
  EXPECT_DOUBLE_EQ(table.merged_liquid_fraction, 0);
  for (const ClassRow& row : table.rows) EXPECT_DOUBLE_EQ(row.frequency, 0);
}

}  // namespace
}  // namespace meniscus::morphology
