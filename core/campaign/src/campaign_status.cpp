#include "meniscus/campaign/campaign_status.hpp"

#include <algorithm>
#include <array>

#include "meniscus/campaign/cell_state.hpp"

namespace meniscus::campaign {
namespace {

CellState cell_state_of(v1::JobState state) {
  switch (state) {
    case v1::JOB_STATE_RUNNING:
      return CellState::kRunning;
    case v1::JOB_STATE_DONE:
      return CellState::kDone;
    case v1::JOB_STATE_FAILED:
      return CellState::kFailed;
    case v1::JOB_STATE_CANCELLED:
      return CellState::kCancelled;
    default:
      return CellState::kQueued;
  }
}

void take_result(v1::CampaignCell& cell, const v1::Summary& summary) {
  cell.set_mu_eff(summary.mu_eff());
  cell.set_mu_eff_err(summary.mu_eff_err());
  cell.set_solid_fraction(summary.solid_fraction());
  cell.set_solid_fraction_err(summary.solid_fraction_err());
  cell.set_measured_inertial_number(summary.inertial_number());
  if (summary.has_reduced_pressure())
    cell.set_measured_reduced_pressure(summary.reduced_pressure());
  cell.set_cpu_s(summary.cpu_s());
  cell.set_worker_wall_s(summary.prep_wall_s() + summary.wall_s());
}

// The quoted CPU time a cell's job still needs: all of it while queued, the part beyond its
// progress while running, none once it has ended (whatever the outcome).
double remaining_cpu_s(const CellRecord& record) {
  const double quoted = record.cell.predicted_cpu_s();
  switch (record.job.state()) {
    case v1::JOB_STATE_QUEUED:
      return quoted;
    case v1::JOB_STATE_RUNNING:
      return quoted * (1 - std::clamp(record.job.progress_fraction(), 0.0, 1.0));
    default:
      return 0;
  }
}

}  // namespace

v1::CampaignStatus campaign_status(v1::CampaignStatus header, std::vector<CellRecord> cells,
                                   double parallel_cpus) {
  v1::CampaignStatus status = std::move(header);
  status.set_cells_total(static_cast<std::uint32_t>(cells.size()));
  std::array<std::uint32_t, 5> per_state{};  // by CellState
  double predicted = 0;
  double remaining = 0;
  for (CellRecord& record : cells) {
    v1::CampaignCell& cell = record.cell;
    const CellState state = cell_state_of(record.job.state());
    cell.set_state(std::string(cell_state_name(state)));
    cell.set_progress_fraction(state == CellState::kDone ? 1.0 : record.job.progress_fraction());
    cell.set_job_started_unix_ms(record.job.started_unix_ms());
    cell.set_job_finished_unix_ms(record.job.finished_unix_ms());
    if (state == CellState::kFailed || state == CellState::kCancelled)
      cell.set_message(record.job.message());
    if (state == CellState::kDone && record.summary) take_result(cell, *record.summary);
    ++per_state.at(static_cast<std::size_t>(state));
    if (cell.reused()) status.set_reused(status.reused() + 1);
    if (record.runs_own_job) {
      status.set_jobs(status.jobs() + 1);
      predicted += cell.predicted_cpu_s();
      remaining += remaining_cpu_s(record);
    }
    *status.add_cells() = std::move(cell);
  }
  status.set_queued(per_state[static_cast<std::size_t>(CellState::kQueued)]);
  status.set_running(per_state[static_cast<std::size_t>(CellState::kRunning)]);
  status.set_done(per_state[static_cast<std::size_t>(CellState::kDone)]);
  status.set_failed(per_state[static_cast<std::size_t>(CellState::kFailed)]);
  status.set_cancelled(per_state[static_cast<std::size_t>(CellState::kCancelled)]);
  status.set_predicted_cpu_s(predicted);
  status.set_remaining_cpu_s(remaining);
  status.set_progress_fraction(predicted > 0 ? 1 - remaining / predicted : 1.0);
  status.set_eta_s(remaining / std::max(parallel_cpus, 1.0));
  return status;
}

v1::CampaignStatus without_cells(v1::CampaignStatus status) {
  status.clear_cells();
  return status;
}

}  // namespace meniscus::campaign
