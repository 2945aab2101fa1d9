#pragma once
// A submitted campaign's state from the jobs its cells follow: each cell takes its job's state
// and, when done, its result; the campaign counts cells per state, the quoted CPU time still to
// run and an ETA from it. Pure: the daemon reads the records, this assembles them.
#include <optional>
#include <vector>

#include "meniscus/v1/bus.pb.h"
#include "meniscus/v1/campaign.pb.h"
#include "meniscus/v1/result.pb.h"

namespace meniscus::campaign {

struct CellRecord {
  // index, grid, scene_key, predicted_cpu_s, job and reused already set.
  v1::CampaignCell cell;
  v1::Job job;
  std::optional<v1::Summary> summary;  // when the job is done
  // The cell's job is one the campaign runs itself (not a reused earlier job, and not the
  // job of an earlier cell with the same scene): its CPU time is the campaign's to spend.
  bool runs_own_job = false;
};

// `header` holds id, name, client, submitted_unix_ms and calibration; the rest is filled.
// `parallel_cpus`: CPUs the executor gives the campaign at once (at least 1 is used).
v1::CampaignStatus campaign_status(v1::CampaignStatus header, std::vector<CellRecord> cells,
                                   double parallel_cpus);

// The status without its cells (list replies and campaign/<id>/progress events).
v1::CampaignStatus without_cells(v1::CampaignStatus status);

}  // namespace meniscus::campaign
