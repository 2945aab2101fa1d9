// The quote of a campaign: the sum of its cells' quotes (each job once), identical cells run one
// job, and the cheapest-first order.
#include "meniscus/campaign/campaign_quote.hpp"

#include <gtest/gtest.h>

#include "campaign_text.hpp"
#include "meniscus/accuracy/choose.hpp"
#include "meniscus/accuracy/model.hpp"
#include "meniscus/common/error.hpp"

namespace meniscus::campaign {
namespace {

std::vector<Cell> cells_of(const std::string& grid_and_more) {
  const LoadedCampaign loaded = testing::parse(testing::sample_campaign(grid_and_more));
  return expand_grid(loaded.campaign, loaded.base);
}

TEST(CampaignQuote, TotalIsTheSumOfTheCellsQuotes) {
  const auto model = accuracy::default_model();
  const auto cells =
      cells_of(R"("grid": {"inertial_number": [0.2, 0.05], "reduced_pressure": [1, 4, "dry"]})");
  const v1::CampaignQuote quote = quote_campaign("t", price_cells(cells, model));
  ASSERT_EQ(quote.cells_size(), 6);
  EXPECT_EQ(quote.jobs(), 6u);
  double sum = 0;
  for (const Cell& cell : cells) {
    const double alone = accuracy::quote_scene(cell.scene, model).predicted_cpu_s();
    EXPECT_DOUBLE_EQ(quote.cells(cell.index).predicted_cpu_s(), alone);
    sum += alone;
  }
  EXPECT_NEAR(quote.predicted_cpu_s(), sum, 1e-12 * sum);
  EXPECT_GT(sum, 0);
}

TEST(CampaignQuote, AccuracyTargetedCellsArePricedWithTheChosenConfiguration) {
  const auto model = accuracy::default_model();
  const auto cells = cells_of(R"("grid": {"inertial_number": [0.1], "reduced_pressure": [2]},
      "accuracy": {"mu_eff_abs": 0.02})");
  ASSERT_EQ(cells.size(), 1u);
  EXPECT_FALSE(cells[0].scene.grains().has_count());  // the target chooses N
  const auto priced = price_cells(cells, model);
  const auto alone = accuracy::resolve_accuracy(cells[0].scene, model);
  EXPECT_EQ(priced[0].quote.quote().particles(), alone.quote.particles());
  EXPECT_DOUBLE_EQ(priced[0].quote.predicted_cpu_s(), alone.quote.predicted_cpu_s());
  EXPECT_FALSE(priced[0].resolved.has_accuracy());
}

TEST(CampaignQuote, CellsWithTheSameSceneRunOneJob) {
  // The quick preset's seed is 1: a run.seed axis of [1, 1] makes two identical scenes.
  const auto cells = cells_of(R"("grid": {"inertial_number": [0.1], "reduced_pressure": [2],
      "run.seed": [1, 1]})");
  const v1::CampaignQuote quote =
      quote_campaign("t", price_cells(cells, accuracy::default_model()));
  ASSERT_EQ(quote.cells_size(), 2);
  EXPECT_EQ(quote.jobs(), 1u);
  EXPECT_EQ(quote.cells(1).same_as(), 0u);
  EXPECT_DOUBLE_EQ(quote.predicted_cpu_s(), quote.cells(0).predicted_cpu_s());
  EXPECT_EQ(quote.cheapest_first_size(), 1);
}

TEST(CampaignQuote, CheapestFirstThenGridOrder) {
  v1::CampaignQuote quote;
  const double costs[] = {30, 10, 20, 10, 5};
  for (std::uint32_t i = 0; i < 5; ++i) {
    auto* cell = quote.add_cells();
    cell->set_index(i);
    cell->set_predicted_cpu_s(costs[i]);
  }
  quote.mutable_cells(2)->set_same_as(0);  // runs no job of its own
  EXPECT_EQ(cheapest_first(quote), (std::vector<std::uint32_t>{4, 1, 3, 0}));
}

TEST(CampaignQuote, LowInertialNumbersCostMore) {
  const auto cells =
      cells_of(R"("grid": {"inertial_number": [0.01, 0.1], "reduced_pressure": [2]})");
  const v1::CampaignQuote quote =
      quote_campaign("t", price_cells(cells, accuracy::default_model()));
  EXPECT_GT(quote.cells(0).predicted_cpu_s(), quote.cells(1).predicted_cpu_s());
  EXPECT_EQ(quote.cheapest_first(0), 1u);
}

TEST(CampaignQuote, ACellThatCannotRunIsNamed) {
  const auto cells = cells_of(R"("grid": {"inertial_number": [0.1], "reduced_pressure": [2],
      "run.timestep_fraction": [0.05, 0.9]})");
  try {
    price_cells(cells, accuracy::default_model());
    FAIL() << "accepted a timestep fraction above the stability bound";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field().rfind("cell 1 (", 0), 0u) << e.field();
    EXPECT_NE(std::string(e.what()).find("run.timestep_fraction"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace meniscus::campaign
