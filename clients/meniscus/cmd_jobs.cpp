// `meniscus jobs [--state S]... [--tag T] [--limit N] [--json]`: the daemon's jobs as a table (or
// a list of meniscus.v1.Job objects, protobuf JSON), newest first.
#include <fmt/format.h>

#include <iostream>
#include <memory>

#include "client_common.hpp"
#include "subcommands.hpp"

namespace meniscus::cli {
namespace {

struct JobsArgs {
  ApiOptions api;
  std::vector<std::string> states;
  std::string tag;
  std::uint32_t limit = 50;
  bool json = false;
};

int list(const JobsArgs& args) {
  v1::ListJobs filter;
  for (const auto& name : args.states) {
    bool known = false;
    for (int value = v1::JobState_MIN; value <= v1::JobState_MAX; ++value) {
      const auto state = static_cast<v1::JobState>(value);
      if (v1::JobState_IsValid(value) && state != v1::JOB_STATE_UNSPECIFIED &&
          bus::job_state_name(state) == name) {
        filter.add_states(state);
        known = true;
      }
    }
    if (!known) {
      std::cerr << "meniscus jobs: --state " << name
                << ": expected queued, running, done, failed or cancelled\n";
      return 2;
    }
  }
  filter.set_tag(args.tag);
  filter.set_limit(args.limit);
  bus::Client client = make_client(args.api);
  const auto jobs = client.list_jobs(filter);
  if (args.json) {
    print_json_list(jobs);
    return 0;
  }

  std::cout << fmt::format("{:>6}  {:<9}  {:>4}  {:>5}  {:>13}  {:>7}  {:<19}  {}\n", "ID", "STATE",
                           "PRIO", "DONE", "STRAIN", "GRAINS", "SUBMITTED", "NAME");
  for (const v1::Job& job : jobs) {
    std::cout << fmt::format("{:>6}  {:<9}  {:>4}  {:>4.0f}%  {:>6.3g}/{:<6.3g}  {:>7}  {:<19}  {}",
                             job.id(), bus::job_state_name(job.state()), job.priority(),
                             100 * job.progress_fraction(), job.strain(), job.target_strain(),
                             job.particles(), local_time(job.submitted_unix_ms()), job.name());
    if (!job.message().empty()) std::cout << "  (" << job.message() << ")";
    std::cout << "\n";
  }
  return 0;
}

}  // namespace

void register_jobs(CLI::App& app, Context& context) {
  auto args = std::make_shared<JobsArgs>();
  CLI::App* cmd = app.add_subcommand("jobs", "list the jobs of meniscusd, newest first");
  cmd->add_option("--state", args->states, "only jobs in this state (repeatable)");
  cmd->add_option("--tag", args->tag, "only jobs with this tag");
  cmd->add_option("--limit", args->limit, "at most this many jobs")->capture_default_str();
  cmd->add_flag("--json", args->json, "a list of job objects (protobuf JSON)");
  set_daemon_callback(*cmd, context, args->api, "jobs", [args] { return list(*args); });
}

}  // namespace meniscus::cli
