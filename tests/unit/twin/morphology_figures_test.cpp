// Fig. 4's data: one figure per liquid content, tomography points sorted by strain, one line per
// simulation over its steady window, empty classes left out.
#include "meniscus/twin/morphology_figures.hpp"

#include <gtest/gtest.h>

namespace meniscus::twin {
namespace {

v1::MorphologyClass morphology_class(const std::string& name, double count, double frequency) {
  v1::MorphologyClass c;
  c.set_name(name);
  c.set_count(count);
  c.set_frequency(frequency);
  return c;
}

v1::TomographyMorphology volume(double liquid_content, double strain, double bridge_frequency) {
  v1::TomographyMorphology t;
  t.set_liquid_content(liquid_content);
  t.set_strain(strain);
  *t.add_classes() = morphology_class("bridge", 10, bridge_frequency);
  *t.add_classes() = morphology_class("trimer", 10, 1 - bridge_frequency);
  *t.add_classes() = morphology_class("pentamer", 0, 0);
  return t;
}

const FigureSeries* series_named(const FigureData& figure, const std::string& label) {
  for (const auto& s : figure.series)
    if (s.label == label) return &s;
  return nullptr;
}

TEST(MorphologyFigures, OneFigurePerLiquidContentWithPointsAndLines) {
  std::vector<v1::TomographyMorphology> volumes = {volume(0.03, 35, 0.6), volume(0.015, 0, 0.9),
                                                   volume(0.031, 0, 0.8)};
  v1::TomographyMorphology no_strain = volume(0.075, 0, 0.5);
  no_strain.clear_strain();
  volumes.push_back(no_strain);
  SimulatedMorphologyRun run;
  run.label = "job 7";
  run.liquid_content = 0.03;
  run.from_strain = 2;
  run.to_strain = 10;
  *run.morphology.add_classes() = morphology_class("bridge", 120.5, 0.7);
  const std::vector<SimulatedMorphologyRun> runs = {run};

  const auto figures = morphology_figures(volumes, runs);
  ASSERT_EQ(figures.size(), 2u);  // 0.015 and 0.03 (with 0.031); 0.075 has no strain
  EXPECT_EQ(figures[0].name, "morphology_eps0.015");
  EXPECT_EQ(figures[1].name, "morphology_eps0.03");

  const FigureData& wet = figures[1];
  const FigureSeries* bridges = series_named(wet, "bridge (tomography)");
  ASSERT_NE(bridges, nullptr);
  EXPECT_FALSE(bridges->line);
  EXPECT_EQ(bridges->x, (std::vector<double>{0, 35}));  // sorted by strain
  EXPECT_EQ(bridges->y, (std::vector<double>{0.8, 0.6}));
  EXPECT_EQ(series_named(wet, "pentamer (tomography)"), nullptr);  // never held

  const FigureSeries* simulated = series_named(wet, "bridge (job 7)");
  ASSERT_NE(simulated, nullptr);
  EXPECT_TRUE(simulated->line);
  EXPECT_EQ(simulated->x, (std::vector<double>{2, 10}));
  EXPECT_EQ(simulated->y, (std::vector<double>{0.7, 0.7}));
  EXPECT_EQ(series_named(figures[0], "bridge (job 7)"), nullptr);
}

TEST(MorphologyFigures, TheMeasuredContentStandsInForAMissingNominalOne) {
  v1::TomographyMorphology t = volume(0.03, 5, 1);
  t.clear_liquid_content();
  t.set_measured_liquid_content(0.0288);
  EXPECT_DOUBLE_EQ(liquid_content_of(t), 0.0288);
  const std::vector<v1::TomographyMorphology> volumes = {t};
  const auto figures = morphology_figures(volumes, {});
  ASSERT_EQ(figures.size(), 1u);
  EXPECT_EQ(figures[0].name, "morphology_eps0.0288");
}

TEST(MorphologyFigures, NothingStoredGivesNoFigure) {
  EXPECT_TRUE(morphology_figures({}, {}).empty());
}

}  // namespace
}  // namespace meniscus::twin
