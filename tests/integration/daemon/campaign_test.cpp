// Campaigns through meniscusd: a grid submitted with `meniscus campaign submit` runs its cells
// cheapest first and ends with the results a local run of each cell gives; a second submission
// of the same grid reuses every stored result; progress events arrive; a cancel stops the jobs
// the campaign created; the state survives a restart.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <thread>

#include "daemon_harness.hpp"
#include "meniscus/campaign/campaign_file.hpp"
#include "meniscus/campaign/grid.hpp"

namespace meniscus::testing {
namespace {

// 2 x 2 cells of the tiny dry scene: two shear rates (the smaller I costs more steps) and two
// friction coefficients; `strain` makes them long enough to cancel.
std::string write_campaign(const std::filesystem::path& dir, const std::string& name,
                           double strain = 1.2) {
  v1::Scene base = tiny_scene(strain);
  base.set_name(name);
  const std::string scene_json = proto::to_json(base);
  const std::string campaign = R"({"name": ")" + name + R"(", "base_scene": )" + scene_json +
                               R"(, "grid": {"inertial_number": [0.1, 0.05],)" +
                               R"( "material.friction": [0.09, 0.3]}})";
  const auto path = dir / (name + ".json");
  std::ofstream(path) << campaign;
  return path.string();
}

std::uint64_t last_line_id(const std::string& out) {
  const auto end = out.find_last_not_of('\n');
  const auto start = out.find_last_of('\n', end);
  return std::stoull(out.substr(start == std::string::npos ? 0 : start + 1));
}

v1::CampaignStatus wait_for_campaign(bus::Client& client, std::uint64_t id,
                                     std::chrono::seconds timeout = std::chrono::seconds(120)) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  v1::CampaignStatus status = client.get_campaign(id);
  while ((status.queued() > 0 || status.running() > 0) &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    status = client.get_campaign(id);
  }
  return status;
}

TEST(Campaign, CellsRunCheapestFirstAndEqualLocalRunsThenASecondSubmissionReusesThem) {
  StartedDaemon started;
  auto& [dir, daemon, client] = started;
  bus::EventSubscriber events(daemon.events());
  events.subscribe("campaign/");
  const std::string file = write_campaign(dir.path(), "tiny grid");

  const CommandResult submitted = run_cli({"campaign", "submit", file, "--api", daemon.api()});
  ASSERT_EQ(submitted.exit_code, 0) << submitted.err;
  const std::uint64_t id = last_line_id(submitted.out);
  const v1::CampaignStatus status = wait_for_campaign(client, id);
  ASSERT_EQ(status.cells_total(), 4u);
  EXPECT_EQ(status.done(), 4u) << status.DebugString();
  EXPECT_EQ(status.jobs(), 4u);
  EXPECT_EQ(status.reused(), 0u);
  EXPECT_DOUBLE_EQ(status.progress_fraction(), 1.0);
  EXPECT_DOUBLE_EQ(status.remaining_cpu_s(), 0.0);

  // Cheapest first: job ids (the queue's order) ascend with the quoted cost.
  std::vector<v1::CampaignCell> by_job(status.cells().begin(), status.cells().end());
  std::sort(by_job.begin(), by_job.end(),
            [](const auto& a, const auto& b) { return a.job() < b.job(); });
  for (std::size_t i = 1; i < by_job.size(); ++i)
    EXPECT_LE(by_job[i - 1].predicted_cpu_s(), by_job[i].predicted_cpu_s()) << i;

  // Each cell's result is what the same scene gives when run here.
  const campaign::LoadedCampaign loaded = campaign::load_campaign(file);
  const auto cells = campaign::expand_grid(loaded.campaign, loaded.base);
  for (const auto& cell : status.cells()) {
    const v1::Summary local = run_locally(cells.at(cell.index()).scene).summary;
    EXPECT_EQ(cell.state(), "done");
    EXPECT_DOUBLE_EQ(cell.mu_eff(), local.mu_eff()) << cell.index();
    EXPECT_DOUBLE_EQ(cell.solid_fraction(), local.solid_fraction()) << cell.index();
  }

  // The progress events end with every cell done.
  std::optional<v1::CampaignStatus> last_event;
  for (int i = 0; i < 20; ++i) {
    auto event = events.receive(std::chrono::milliseconds(500));
    if (!event) break;
    EXPECT_EQ(event->topic, "campaign/" + std::to_string(id) + "/progress");
    last_event = event->event.campaign_progress();
  }
  ASSERT_TRUE(last_event.has_value());
  EXPECT_EQ(last_event->done(), 4u);
  EXPECT_EQ(last_event->cells_size(), 0);

  // The same grid again (another name: the reuse key leaves names out) runs nothing.
  const std::string again = write_campaign(dir.path(), "tiny grid again");
  const CommandResult resubmitted = run_cli({"campaign", "submit", again, "--api", daemon.api()});
  ASSERT_EQ(resubmitted.exit_code, 0) << resubmitted.err;
  const v1::CampaignStatus reused = client.get_campaign(last_line_id(resubmitted.out));
  EXPECT_EQ(reused.done(), 4u);
  EXPECT_EQ(reused.reused(), 4u);
  EXPECT_EQ(reused.jobs(), 0u);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(reused.cells(i).job(), status.cells(i).job());

  // status --json: cells with state, the grid values and the result.
  const CommandResult json =
      run_cli({"campaign", "status", std::to_string(id), "--json", "--api", daemon.api()});
  ASSERT_EQ(json.exit_code, 0) << json.err;
  EXPECT_NE(json.out.find(R"({"index":0,"inertial_number":0.1,"material.friction":0.09,)"),
            std::string::npos)
      << json.out;
  EXPECT_NE(json.out.find(R"("state":"done")"), std::string::npos) << json.out;

  // The report of a dry grid: Fig. 6a/6b from the daemon's cells (no liquid, so no Eq. 9 fit).
  const auto out = dir.path() / "report";
  const CommandResult report = run_cli(
      {"campaign", "report", std::to_string(id), "--out", out.string(), "--api", daemon.api()});
  ASSERT_EQ(report.exit_code, 0) << report.err;
  const std::string fig6a = read_text(out / "fig6a.csv");
  EXPECT_EQ(std::count(fig6a.begin(), fig6a.end(), '\n'), 5) << fig6a;  // header + 4 cells

  // After a restart the campaigns are still there.
  EXPECT_EQ(daemon.terminate(), 0);
  daemon.start();
  bus::Client after(daemon.client_options());
  EXPECT_EQ(after.list_campaigns().size(), 2u);
  EXPECT_EQ(after.get_campaign(id).done(), 4u);
  EXPECT_EQ(daemon.terminate(), 0);
}

TEST(Campaign, CancelStopsTheJobsTheCampaignCreated) {
  StartedDaemon started;
  auto& [dir, daemon, client] = started;
  const CommandResult submitted = run_cli(
      {"campaign", "submit", write_campaign(dir.path(), "long grid", 50.0), "--api", daemon.api()});
  ASSERT_EQ(submitted.exit_code, 0) << submitted.err;
  const std::uint64_t id = last_line_id(submitted.out);
  const CommandResult cancelled =
      run_cli({"campaign", "cancel", std::to_string(id), "--api", daemon.api()});
  EXPECT_EQ(cancelled.exit_code, 0) << cancelled.err;
  const v1::CampaignStatus status = wait_for_campaign(client, id, std::chrono::seconds(10));
  EXPECT_EQ(status.cancelled(), 4u) << status.DebugString();
  for (const auto& cell : status.cells()) EXPECT_EQ(cell.state(), "cancelled");
  EXPECT_EQ(daemon.terminate(), 0);
}

TEST(Campaign, ABadCellIsRefusedNamingItAndNothingIsQueued) {
  StartedDaemon started({"--max-particles", "50"});
  auto& [dir, daemon, client] = started;
  const CommandResult submitted =
      run_cli({"campaign", "submit", write_campaign(dir.path(), "too big"), "--api", daemon.api()});
  EXPECT_NE(submitted.exit_code, 0);
  EXPECT_NE(submitted.err.find("cell 0 ("), std::string::npos) << submitted.err;
  EXPECT_NE(submitted.err.find("max_particles"), std::string::npos) << submitted.err;
  EXPECT_TRUE(client.list_campaigns().empty());
  EXPECT_TRUE(client.list_jobs().empty());
  EXPECT_EQ(daemon.terminate(), 0);
}

}  // namespace
}  // namespace meniscus::testing
