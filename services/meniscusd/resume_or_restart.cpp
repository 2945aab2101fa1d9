#include "resume_or_restart.hpp"

#include <spdlog/spdlog.h>

#include "meniscus/common/error.hpp"

namespace meniscus::daemon {

runner::RunResult run_resuming(const v1::Scene& scene, runner::RunOptions options,
                               std::uint64_t job_id, const std::string& checkpoint_name) {
  if (!options.resume_from) return runner::run_scene(scene, options);
  try {
    return runner::run_scene(scene, options);
  } catch (const InputError& e) {
    if (e.field() != "checkpoint") throw;
    spdlog::warn("job {}: its checkpoint ({}) is unusable, {}; starting again from the beginning",
                 job_id, checkpoint_name, e.what());
  }
  options.resume_from.reset();
  return runner::run_scene(scene, options);
}

}  // namespace meniscus::daemon
