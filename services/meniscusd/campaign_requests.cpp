#include "campaign_requests.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <map>

#include "job_admission.hpp"
#include "job_cancel.hpp"
#include "meniscus/accuracy/calibration.hpp"
#include "meniscus/campaign/campaign_quote.hpp"
#include "meniscus/campaign/grid.hpp"
#include "meniscus/scene/scene_io.hpp"
#include "meniscus/storage/campaign_store.hpp"
#include "meniscus/storage/job_store.hpp"
#include "refusal.hpp"

namespace meniscus::daemon {
namespace {

constexpr std::uint32_t kDefaultListLimit = 1000;

// The cell's own job, if it runs one: it is neither the same scene as an earlier cell nor a
// result that exists already.
storage::NewJob new_cell_job(const v1::SubmitCampaign& submit, std::uint32_t index,
                             const AdmittedScene& admitted, const ActiveModel& model,
                             const std::string& request_id, const std::string& client) {
  const v1::Scene& scene = submit.cells(static_cast<int>(index)).scene();
  storage::NewJob job;
  job.request_id = request_id + "/cell/" + std::to_string(index);
  job.client = client;
  job.name = scene.name();
  job.priority = submit.priority();
  job.scene_json = scene::scene_to_json(scene);
  job.particles = admitted.particles;
  job.target_strain = admitted.target_strain;
  job.scene_key = admitted.scene_key;
  if (scene.has_accuracy()) {
    job.accuracy_model_id = model.id;
    job.accuracy_model = model.label;
    if (model.calibration)
      job.cost_calibration_json = accuracy::calibration_to_json(*model.calibration);
  }
  return job;
}

}  // namespace

CampaignRequests::CampaignRequests(const DaemonConfig& config, storage::Writer& writer,
                                   Scheduler& scheduler, CampaignProgress& progress,
                                   const MachineCalibration* calibration)
    : config_(config),
      writer_(writer),
      scheduler_(scheduler),
      progress_(progress),
      models_(config.db_path, writer),
      reader_(storage::Database::open(config.db_path)) {
  models_.set_calibration(calibration);
}

bool CampaignRequests::handle(const v1::Request& request, const Caller& caller, v1::Reply& reply) {
  switch (request.body_case()) {
    case v1::Request::kSubmitCampaign:
      *reply.mutable_submit_campaign() =
          submit(request.submit_campaign(), request.request_id(), caller.name);
      return true;
    case v1::Request::kGetCampaign:
      *reply.mutable_get_campaign()->mutable_campaign() =
          require(request.get_campaign().campaign_id());
      return true;
    case v1::Request::kListCampaigns: {
      const std::uint32_t limit = request.list_campaigns().limit();
      v1::ListCampaignsReply& listed = *reply.mutable_list_campaigns();  // set even when empty
      for (auto& status :
           progress_.list(limit == 0 ? kDefaultListLimit : std::min(limit, kDefaultListLimit)))
        *listed.add_campaigns() = std::move(status);
      return true;
    }
    case v1::Request::kCancelCampaign:
      *reply.mutable_cancel_campaign()->mutable_campaign() =
          cancel(request.cancel_campaign().campaign_id(), caller);
      return true;
    default:
      return false;
  }
}

v1::CampaignStatus CampaignRequests::require(std::uint64_t campaign_id) {
  check_row_id(campaign_id, "campaign", "campaign_id");
  auto status = progress_.status(campaign_id);
  if (!status) {
    throw Refusal(v1::Error::NOT_FOUND, "no campaign " + std::to_string(campaign_id),
                  "campaign_id");
  }
  return *std::move(status);
}

v1::SubmitCampaignReply CampaignRequests::submit(const v1::SubmitCampaign& submit,
                                                 const std::string& request_id,
                                                 const std::string& client) {
  if (request_id.empty()) {
    throw Refusal(v1::Error::INVALID_ARGUMENT, "a SubmitCampaign needs a request_id", "request_id");
  }
  check_text(request_id, kMaxNameLength, "request_id");
  check_text(submit.name(), kMaxNameLength, "name");
  v1::SubmitCampaignReply reply;
  if (const auto existing = storage::CampaignStore(reader_).campaign_for_request(request_id)) {
    *reply.mutable_campaign() = require(*existing);
    reply.set_duplicate(true);
    return reply;
  }
  const auto cell_count = static_cast<std::uint32_t>(submit.cells_size());
  if (cell_count == 0)
    throw Refusal(v1::Error::INVALID_ARGUMENT, "a campaign needs at least one cell", "cells");
  if (cell_count > config_.max_campaign_cells) {
    throw Refusal(v1::Error::LIMIT_EXCEEDED,
                  std::to_string(cell_count) + " cells is over the limit max_campaign_cells = " +
                      std::to_string(config_.max_campaign_cells),
                  "max_campaign_cells");
  }

  // Every cell is admitted like a job and priced with the model fixed now.
  const ActiveModel model = models_.active();
  std::vector<AdmittedScene> admitted;
  std::vector<campaign::PricedCell> priced;
  for (std::uint32_t index = 0; index < cell_count; ++index) {
    const v1::CampaignCellScene& cell = submit.cells(static_cast<int>(index));
    const std::string where = "cells[" + std::to_string(index) + "]";
    try {
      check_text(cell.scene().name(), kMaxNameLength, "scene.name");
      admitted.push_back(admit_scene(cell.scene(), model, config_));
    } catch (const Refusal& e) {
      throw Refusal(e.code(),
                    "cell " + std::to_string(index) + " (" + campaign::cell_label(cell.grid()) +
                        "): " + e.what(),
                    where + "." + e.field());
    }
    campaign::PricedCell out;
    out.resolved = admitted.back().resolved;
    v1::CampaignCellQuote& q = out.quote;
    q.set_index(index);
    *q.mutable_grid() = cell.grid();
    q.set_scene_key(admitted.back().scene_key);
    q.set_predicted_cpu_s(admitted.back().quote.predicted_cpu_s());
    *q.mutable_quote() = admitted.back().quote;
    priced.push_back(std::move(out));
  }
  campaign::mark_same_scenes(priced);
  const v1::CampaignQuote quote = campaign::quote_campaign(submit.name(), priced);

  // Own jobs in cheapest-first order (job ids, and so the queue, follow it), then the cells that
  // share an earlier cell's scene.
  storage::NewCampaign stored;
  stored.request_id = request_id;
  stored.name = submit.name();
  stored.client = client;
  stored.campaign_json = submit.campaign_json();
  stored.calibration = model.calibration_label;
  storage::JobStore jobs(reader_);
  auto stored_cell = [&](std::uint32_t index) {
    storage::NewCampaignCell cell;
    cell.index = index;
    cell.grid = submit.cells(static_cast<int>(index)).grid();
    cell.scene_key = admitted[index].scene_key;
    cell.predicted_cpu_s = priced[index].quote.predicted_cpu_s();
    return cell;
  };
  for (const std::uint32_t index : quote.cheapest_first()) {
    storage::NewCampaignCell cell = stored_cell(index);
    if (const auto existing = jobs.reusable_job(cell.scene_key))
      cell.job = storage::ExistingJob{*existing};
    else
      cell.job = new_cell_job(submit, index, admitted[index], model, request_id, client);
    stored.cells.push_back(std::move(cell));
  }
  for (const auto& p : priced) {
    if (!p.quote.has_same_as()) continue;
    storage::NewCampaignCell cell = stored_cell(p.quote.index());
    cell.job = storage::SameAsCell{p.quote.same_as()};
    stored.cells.push_back(std::move(cell));
  }
  const storage::InsertedCampaign inserted = writer_.run(
      [&](storage::Database& db) { return storage::CampaignStore(db).insert_campaign(stored); });
  for (const std::uint64_t job_id : inserted.created_jobs)
    scheduler_.enqueue(job_id, submit.priority());
  spdlog::info("campaign {} submitted by {}: '{}' ({} cells, {} new jobs, predicted {:.4g} CPU s)",
               inserted.campaign_id, client, submit.name(), cell_count,
               inserted.created_jobs.size(), quote.predicted_cpu_s());
  progress_.publish(inserted.campaign_id);
  *reply.mutable_campaign() = require(inserted.campaign_id);
  reply.set_duplicate(inserted.duplicate);
  *reply.mutable_quote() = quote;
  return reply;
}

v1::CampaignStatus CampaignRequests::cancel(std::uint64_t campaign_id, const Caller& caller) {
  const v1::CampaignStatus campaign = require(campaign_id);
  require_owner(caller, campaign.client(), "campaign " + std::to_string(campaign_id));
  for (const auto& cell : storage::CampaignStore(reader_).cells(campaign_id))
    if (cell.origin == storage::JobOrigin::kCreated)
      request_cancel(scheduler_, writer_, cell.job_id);
  spdlog::info("campaign {}: cancel requested", campaign_id);
  progress_.publish(campaign_id);
  return require(campaign_id);
}

}  // namespace meniscus::daemon
