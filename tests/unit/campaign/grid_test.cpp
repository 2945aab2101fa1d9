// Expanding a campaign's grid: how many cells, which scene field each value lands in, the "dry"
// rule, and the refusals that name the field (as scenes do).
#include "meniscus/campaign/grid.hpp"

#include <gtest/gtest.h>

#include "campaign_text.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/scene/derive.hpp"

namespace meniscus::campaign {
namespace {

using testing::parse;
using testing::sample_campaign;

std::vector<Cell> expand(const std::string& json) {
  const LoadedCampaign loaded = parse(json);
  return expand_grid(loaded.campaign, loaded.base);
}

// The field an InputError names, for refusals.
std::string refused_field(const std::string& json) {
  try {
    expand(json);
  } catch (const InputError& e) {
    return e.field();
  }
  return "(accepted)";
}

TEST(CampaignGrid, CountsAreTheProductOfTheAxesWithOneDryColumn) {
  const auto cells = expand(sample_campaign(R"("grid": {
      "inertial_number": [0.01, 0.1], "reduced_pressure": [1, 5, "dry"],
      "liquid_content": [0.015, 0.03, 0.075]})"));
  // Wet: 2 P* x 3 liquid contents x 2 I; dry: 2 I, once (no liquid content).
  ASSERT_EQ(cells.size(), 2u * 3u * 2u + 2u);
  for (std::size_t i = 0; i < cells.size(); ++i) EXPECT_EQ(cells[i].index, i);
}

TEST(CampaignGrid, ValuesLandInTheSceneFieldsTheyReplace) {
  const auto cells = expand(sample_campaign(R"("grid": {
      "inertial_number": [0.01, 0.1], "reduced_pressure": [2], "liquid_content": [0.075]},
      "base_scene": {"shear": {"normal_stress_pa": 300}, "grains": {"count": 256}})"));
  ASSERT_EQ(cells.size(), 2u);
  const v1::Scene& s = cells[1].scene;
  EXPECT_DOUBLE_EQ(s.shear().inertial_number(), 0.1);
  EXPECT_DOUBLE_EQ(s.shear().reduced_pressure(), 2);
  EXPECT_FALSE(s.shear().has_normal_stress_pa());  // the P* axis replaces the base's sigma_n
  EXPECT_DOUBLE_EQ(s.effects().capillary().liquid_content(), 0.075);
  EXPECT_EQ(s.grains().count(), 256u);              // a fixed knob from the base scene
  EXPECT_DOUBLE_EQ(s.material().friction(), 0.09);  // the sample's material
  EXPECT_DOUBLE_EQ(s.effects().capillary().surface_tension_n_m(), 0.0206);
  EXPECT_DOUBLE_EQ(s.material().stiffness_level(), 1e3);  // the quick preset
  EXPECT_DOUBLE_EQ(cells[1].grid.fields().at("inertial_number").number_value(), 0.1);
  const scene::RunPlan plan = scene::plan_run(s, 1);
  ASSERT_TRUE(plan.reduced_pressure);
  EXPECT_NEAR(*plan.reduced_pressure, 2, 1e-12);
  EXPECT_NE(s.name().find("I = 0.1"), std::string::npos);
}

TEST(CampaignGrid, OrderIsPressureThenLiquidContentThenInertialNumber) {
  const auto cells = expand(sample_campaign(R"("grid": {
      "inertial_number": [0.01, 0.1], "reduced_pressure": [1, 5], "liquid_content": [0.015, 0.03]})"));
  ASSERT_EQ(cells.size(), 8u);
  EXPECT_DOUBLE_EQ(cells[1].scene.shear().inertial_number(), 0.1);
  EXPECT_DOUBLE_EQ(cells[2].scene.effects().capillary().liquid_content(), 0.03);
  EXPECT_DOUBLE_EQ(cells[4].scene.shear().reduced_pressure(), 5);
}

TEST(CampaignGrid, DryCellsHaveNoLiquidAtTheSigmaNOfTheLargestPressure) {
  const auto cells = expand(sample_campaign(R"("grid": {
      "inertial_number": [0.05], "reduced_pressure": [1, 4, "dry"]})"));
  ASSERT_EQ(cells.size(), 3u);
  const v1::Scene& dry = cells[2].scene;
  EXPECT_FALSE(dry.effects().has_capillary());
  EXPECT_FALSE(dry.effects().has_viscous_bridge());
  EXPECT_FALSE(dry.shear().has_reduced_pressure());
  EXPECT_EQ(cells[2].grid.fields().at("reduced_pressure").string_value(), "dry");
  // sigma_n of P* = 4: 4 F0 / d^2 = 4 x 129.4 Pa for this oil and these grains (physics.md 1).
  const double sigma_4 = scene::plan_run(cells[1].scene, 1).normal_stress_pa;
  EXPECT_NEAR(dry.shear().normal_stress_pa(), sigma_4, 1e-9 * sigma_4);
  EXPECT_NEAR(sigma_4, 4 * 129.4, 2.0);  // cos(3 deg) of the contact angle
  EXPECT_NO_THROW(scene::plan_run(dry, 1));
}

TEST(CampaignGrid, DryCellsTakeTheBaseNormalStressWhenItGivesOne) {
  const auto cells = expand(sample_campaign(R"("grid": {"reduced_pressure": ["dry", 2]},
      "base_scene": {"shear": {"inertial_number": 0.02, "normal_stress_pa": 250}})"));
  ASSERT_EQ(cells.size(), 2u);
  EXPECT_DOUBLE_EQ(cells[0].scene.shear().normal_stress_pa(), 250);
  EXPECT_DOUBLE_EQ(cells[1].scene.shear().reduced_pressure(), 2);
}

TEST(CampaignGrid, AnyScalarSceneFieldIsAnAxis) {
  const auto cells = expand(sample_campaign(R"("grid": {"inertial_number": [0.05],
      "reduced_pressure": [2], "material.friction": [0.09, 0.3], "grains.count": [400, 800]})"));
  ASSERT_EQ(cells.size(), 4u);
  // Other axes by name: grains.count before material.friction, the last fastest.
  EXPECT_EQ(cells[1].scene.grains().count(), 400u);
  EXPECT_DOUBLE_EQ(cells[1].scene.material().friction(), 0.3);
  EXPECT_EQ(cells[2].scene.grains().count(), 800u);
  EXPECT_DOUBLE_EQ(cells[3].grid.fields().at("material.friction").number_value(), 0.3);
}

TEST(CampaignGrid, AnUnknownAxisIsRefusedByName) {
  EXPECT_EQ(refused_field(sample_campaign(R"("grid": {"material.friction_coefficient": [0.1]})")),
            "grid.material.friction_coefficient");
  EXPECT_EQ(refused_field(sample_campaign(R"("grid": {"temperature": [300]})")),
            "grid.temperature");
  EXPECT_EQ(refused_field(sample_campaign(R"("grid": {"material": [1]})")), "grid.material");
  EXPECT_EQ(refused_field(sample_campaign(R"("grid": {"shear.normal_stress_pa": [100]})")),
            "grid.shear.normal_stress_pa");
}

TEST(CampaignGrid, AnUnknownTopLevelFieldIsRefusedByName) {
  try {
    parse(sample_campaign(R"("grid": {}, "axes": {"inertial_number": [0.1]})"));
    FAIL() << "accepted an unknown field";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "test.json");
    EXPECT_NE(std::string(e.what()).find("axes"), std::string::npos) << e.what();
  }
}

TEST(CampaignGrid, BadValuesAreRefusedByPosition) {
  EXPECT_EQ(refused_field(sample_campaign(R"("grid": {"inertial_number": [0.1, "fast"]})")),
            "grid.inertial_number[1]");
  EXPECT_EQ(refused_field(sample_campaign(R"("grid": {"inertial_number": [-0.1]})")),
            "grid.inertial_number[0]");
  EXPECT_EQ(refused_field(sample_campaign(R"("grid": {"reduced_pressure": [1, "wet"]})")),
            "grid.reduced_pressure[1]");
  EXPECT_EQ(refused_field(sample_campaign(R"("grid": {"liquid_content": []})")),
            "grid.liquid_content");
  EXPECT_EQ(refused_field(sample_campaign(R"("grid": {"grains.count": [400, 2.5]})")),
            "grid.grains.count[1]");
  EXPECT_EQ(refused_field(sample_campaign(R"("grid": {"material.friction": [true]})")),
            "grid.material.friction[0]");
}

TEST(CampaignGrid, APressureNeedsALiquid) {
  const std::string dry_base = R"({"name": "d", "base_scene": {
      "grains": {"count": 250, "diameter_m": 0.0005, "density_kg_m3": 1050},
      "material": {"young_modulus_pa": 3.4e9, "poisson_ratio": 0.35, "friction": 0.09},
      "shear": {"inertial_number": 0.1, "normal_stress_pa": 100}},
      "grid": {"reduced_pressure": [2]}})";
  EXPECT_EQ(refused_field(dry_base), "grid.reduced_pressure[0]");
}

TEST(CampaignGrid, ACampaignNeedsABase) {
  EXPECT_THROW(parse(R"({"name": "x", "grid": {"inertial_number": [0.1]}})"), InputError);
}

}  // namespace
}  // namespace meniscus::campaign

namespace meniscus::campaign {
namespace {

TEST(CampaignGrid, AxesComeInTheOrderTheGridVariesThem) {
  google::protobuf::Struct a, b;
  (*a.mutable_fields())["inertial_number"].set_number_value(0.01);
  (*a.mutable_fields())["material.friction"].set_number_value(0.3);
  (*b.mutable_fields())["reduced_pressure"].set_string_value("dry");
  (*b.mutable_fields())["grains.count"].set_number_value(400);
  const std::vector<std::string> expected = {"reduced_pressure", "inertial_number", "grains.count",
                                             "material.friction"};
  EXPECT_EQ(grid_axes({&a, &b}), expected);
}

}  // namespace
}  // namespace meniscus::campaign
