#pragma once
// Measuring the configurations of `meniscus study accuracy`: each one runs here (one after the
// other) or as a meniscusd job (all submitted at once), or is reused from OUT/runs/<label>/ when
// a run of the same scene finished ok there, so that an interrupted study resumes.
#include <filesystem>
#include <vector>

#include "client_common.hpp"
#include "meniscus/accuracy/study.hpp"
#include "study_row.hpp"

namespace meniscus::cli {

struct StudyRunOptions {
  int threads = 1;  // for each local run's force computation
  bool via_daemon = false;
  ApiOptions api;
};

// One row per configuration of the plan, in its order, with `ok` set; each run's files (scene,
// summary, series) in OUT/runs/<label>/.
std::vector<StudyRow> measure_all(const accuracy::StudyPlan& plan, const std::filesystem::path& out,
                                  const StudyRunOptions& options);

}  // namespace meniscus::cli
