// A campaign's state from its cells' jobs: per-state counts, results of done cells, the quoted
// CPU time still to run and the ETA from it.
#include "meniscus/campaign/campaign_status.hpp"

#include <gtest/gtest.h>

namespace meniscus::campaign {
namespace {

CellRecord record(std::uint32_t index, double predicted_cpu_s, v1::JobState state,
                  double progress = 0, bool own = true) {
  CellRecord r;
  r.cell.set_index(index);
  r.cell.set_predicted_cpu_s(predicted_cpu_s);
  r.cell.set_job(100 + index);
  r.cell.set_reused(!own);
  r.job.set_id(100 + index);
  r.job.set_state(state);
  r.job.set_progress_fraction(progress);
  r.runs_own_job = own;
  return r;
}

TEST(CampaignStatus, CountsCellsAndPricesWhatIsLeft) {
  std::vector<CellRecord> cells;
  cells.push_back(record(0, 10, v1::JOB_STATE_DONE, 1));
  cells.back().summary.emplace();
  cells.back().summary->set_mu_eff(0.41);
  cells.back().summary->set_mu_eff_err(0.01);
  cells.back().summary->set_solid_fraction(0.6);
  cells.back().summary->set_cpu_s(12);
  cells.push_back(record(1, 20, v1::JOB_STATE_RUNNING, 0.25));
  cells.push_back(record(2, 30, v1::JOB_STATE_QUEUED));
  cells.push_back(record(3, 40, v1::JOB_STATE_FAILED));
  cells.back().job.set_message("numerical failure");
  cells.push_back(record(4, 50, v1::JOB_STATE_DONE, 1, /*own=*/false));  // reused: not priced

  v1::CampaignStatus header;
  header.set_id(7);
  const v1::CampaignStatus status = campaign_status(header, cells, /*parallel_cpus=*/2);
  EXPECT_EQ(status.id(), 7u);
  EXPECT_EQ(status.cells_total(), 5u);
  EXPECT_EQ(status.done(), 2u);
  EXPECT_EQ(status.running(), 1u);
  EXPECT_EQ(status.queued(), 1u);
  EXPECT_EQ(status.failed(), 1u);
  EXPECT_EQ(status.cancelled(), 0u);
  EXPECT_EQ(status.reused(), 1u);
  EXPECT_EQ(status.jobs(), 4u);
  // Own jobs quote 10 + 20 + 30 + 40 = 100 CPU s; left: 20 x (1 - 0.25) + 30 = 45 (the failed
  // one needs nothing more); ETA 45 / 2 CPUs.
  EXPECT_DOUBLE_EQ(status.predicted_cpu_s(), 100);
  EXPECT_DOUBLE_EQ(status.remaining_cpu_s(), 45);
  EXPECT_DOUBLE_EQ(status.progress_fraction(), 0.55);
  EXPECT_DOUBLE_EQ(status.eta_s(), 22.5);

  ASSERT_EQ(status.cells_size(), 5);
  EXPECT_EQ(status.cells(0).state(), "done");
  EXPECT_DOUBLE_EQ(status.cells(0).mu_eff(), 0.41);
  EXPECT_DOUBLE_EQ(status.cells(0).cpu_s(), 12);
  EXPECT_EQ(status.cells(1).state(), "running");
  EXPECT_FALSE(status.cells(1).has_mu_eff());
  EXPECT_EQ(status.cells(2).state(), "queued");
  EXPECT_EQ(status.cells(3).state(), "failed");
  EXPECT_EQ(status.cells(3).message(), "numerical failure");
  EXPECT_TRUE(status.cells(4).reused());
  EXPECT_EQ(without_cells(status).cells_size(), 0);
}

TEST(CampaignStatus, ACampaignOfReusedResultsIsCompleteAtOnce) {
  std::vector<CellRecord> cells = {record(0, 10, v1::JOB_STATE_DONE, 1, false)};
  const v1::CampaignStatus status = campaign_status({}, cells, 0);
  EXPECT_EQ(status.jobs(), 0u);
  EXPECT_DOUBLE_EQ(status.progress_fraction(), 1.0);
  EXPECT_DOUBLE_EQ(status.eta_s(), 0.0);
}

}  // namespace
}  // namespace meniscus::campaign
