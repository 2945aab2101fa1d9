#include "client_watch.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <iostream>

#include "progress_bar.hpp"

namespace meniscus::cli {
namespace {

using Clock = std::chrono::steady_clock;

// Without an event for this long, ask the daemon directly.
constexpr auto kPollAfterSilence = std::chrono::seconds(2);

runner::Progress from_event(const v1::JobProgress& event) {
  runner::Progress progress;
  progress.phase = event.phase();
  progress.step = event.step();
  progress.strain = event.strain();
  progress.target_strain = event.target_strain();
  progress.steps_per_s = event.steps_per_s();
  progress.eta_s = event.eta_s();
  progress.mu_eff = event.mu_eff();
  progress.solid_fraction = event.solid_fraction();
  return progress;
}

int report_outcome(bus::Client& client, const v1::Job& job) {
  if (job.state() == v1::JOB_STATE_DONE) {
    const v1::Summary summary = client.get_result(job.id()).summary();
    std::cout << fmt::format(
                     "job {} done: mu_eff {:.4f} +- {:.4f}, solid_fraction {:.4f} +- {:.4f}",
                     job.id(), summary.mu_eff(), summary.mu_eff_err(), summary.solid_fraction(),
                     summary.solid_fraction_err())
              << std::endl;
    return 0;
  }
  std::cout << "job " << job.id() << " " << bus::job_state_name(job.state())
            << (job.message().empty() ? "" : ": " + job.message()) << std::endl;
  return 1;
}

}  // namespace

int watch_job(bus::Client& client, const ApiOptions& options, std::uint64_t job_id) {
  // Subscribe before the first look at the job, so that nothing between the two is missed.
  bus::EventSubscriber events = make_subscriber(options);
  events.subscribe(bus::job_topic_prefix(job_id));
  v1::Job job = client.get_job(job_id);

  ProgressPrinter printer(isatty(STDERR_FILENO) != 0);
  auto last_heard = Clock::now();
  while (!is_final(job.state())) {
    const auto event = events.receive(std::chrono::milliseconds(500));
    if (event && event->event.has_job_progress()) {
      printer.update(from_event(event->event.job_progress()));
      last_heard = Clock::now();
    } else if (event && event->event.has_job_done()) {
      job = client.get_job(job_id);  // the stored outcome is the authority
      if (!is_final(job.state())) last_heard = Clock::now();
    } else if (Clock::now() - last_heard >= kPollAfterSilence) {
      job = client.get_job(job_id);
      last_heard = Clock::now();
      if (job.state() == v1::JOB_STATE_RUNNING) {
        runner::Progress progress;
        progress.phase = job.strain() > 0 ? "shear" : "preparation";
        progress.strain = job.strain();
        progress.target_strain = job.target_strain();
        progress.eta_s = -1;  // unknown from the stored record
        printer.update(progress);
      }
    }
  }
  printer.finish();
  return report_outcome(client, job);
}

}  // namespace meniscus::cli
