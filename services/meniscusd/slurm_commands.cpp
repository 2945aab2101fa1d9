#include "slurm_commands.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

#include "child_process.hpp"

namespace meniscus::daemon {
namespace {

constexpr std::chrono::seconds kCommandTimeout{30};

std::string first_line(const std::string& text) {
  const auto end = text.find('\n');
  return text.substr(0, end);
}

// "Key=Value" of a one-line scontrol record (values hold no spaces for the keys read here).
std::optional<std::string> record_value(const std::string& record, const std::string& key) {
  std::istringstream words(record);
  std::string word;
  const std::string prefix = key + "=";
  while (words >> word) {
    if (word.rfind(prefix, 0) == 0) return word.substr(prefix.size());
  }
  return std::nullopt;
}

std::runtime_error command_failed(const std::string& what, const ChildResult& r) {
  if (r.timed_out) return std::runtime_error(what + ": no answer within 30 s");
  std::string message = first_line(r.err.empty() ? r.out : r.err);
  return std::runtime_error(what + " failed (exit " + std::to_string(r.exit_code) +
                            "): " + message);
}

}  // namespace

std::string shell_quoted(const std::string& text) {
  std::string out = "'";
  for (const char c : text) {
    if (c == '\'')
      out += "'\\''";
    else
      out += c;
  }
  return out + "'";
}

int time_limit_minutes(double predicted_cpu_s, int attempt, const SlurmSettings& settings) {
  const double cpus = std::max(settings.cpus_per_job, 1);
  const double minutes = predicted_cpu_s / cpus * settings.time_limit_margin / 60.0;
  const double doubled = minutes * std::pow(2.0, std::max(attempt - 1, 0));
  const double limit = std::max(std::ceil(doubled), double(settings.min_time_limit_min));
  // Slurm's limit is an int of minutes; a year is more than any quote should ask.
  return static_cast<int>(std::min(limit, 525600.0));
}

std::string slurm_job_name(std::uint64_t job_id) {
  return "meniscus-" + std::to_string(job_id);
}

std::string batch_script(const BatchJob& job, const SlurmSettings& settings) {
  std::ostringstream s;
  s << "#!/bin/sh\n";
  s << "#SBATCH --job-name=" << (job.name.empty() ? slurm_job_name(job.job_id) : job.name) << "\n";
  s << "#SBATCH --output=" << job.job_dir << "/slurm.out\n";
  s << "#SBATCH --open-mode=append\n";
  s << "#SBATCH --requeue\n";
  s << "#SBATCH --nodes=1\n";
  s << "#SBATCH --ntasks=1\n";
  s << "#SBATCH --cpus-per-task=" << std::max(settings.cpus_per_job, 1) << "\n";
  s << "#SBATCH --time=" << job.time_limit_min << "\n";
  s << "#SBATCH --signal=B:TERM@" << settings.checkpoint_warning_s << "\n";
  if (!settings.partition.empty()) s << "#SBATCH --partition=" << settings.partition << "\n";
  if (!settings.account.empty()) s << "#SBATCH --account=" << settings.account << "\n";
  for (const auto& line : settings.extra_sbatch_lines) s << line << "\n";
  s << "exec";
  for (const auto& arg : job.worker_argv) s << " " << shell_quoted(arg);
  s << "\n";
  return s.str();
}

std::optional<std::uint64_t> parse_sbatch_id(const std::string& out) {
  const std::string line = first_line(out);
  const std::string id = line.substr(0, line.find(';'));
  if (id.empty() || id.size() > 19 ||
      !std::all_of(id.begin(), id.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return std::nullopt;
  return std::stoull(id);
}

std::map<std::uint64_t, SlurmQueueEntry> parse_squeue(const std::string& out) {
  std::map<std::uint64_t, SlurmQueueEntry> states;
  std::istringstream lines(out);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string id;
    SlurmQueueEntry entry;
    if (!(words >> id >> entry.state)) continue;
    words >> entry.name;
    if (const auto parsed = parse_sbatch_id(id)) states[*parsed] = entry;
  }
  return states;
}

std::optional<SlurmJobRecord> parse_scontrol_job(const std::string& out) {
  const auto state = record_value(out, "JobState");
  if (!state) return std::nullopt;
  SlurmJobRecord record;
  record.state = *state;
  record.name = record_value(out, "JobName").value_or("");
  record.reason = record_value(out, "Reason").value_or("");
  const auto restarts = record_value(out, "Restarts").value_or("0");
  record.restarts = restarts.empty() ? 0 : std::atoi(restarts.c_str());
  return record;
}

bool slurm_state_is_active(const std::string& state) {
  static const std::set<std::string> ended = {
      "COMPLETED", "CANCELLED", "FAILED",        "TIMEOUT", "NODE_FAIL",   "PREEMPTED",
      "BOOT_FAIL", "DEADLINE",  "OUT_OF_MEMORY", "REVOKED", "SPECIAL_EXIT"};
  // "CANCELLED by 0" is how some versions print it.
  return !ended.contains(state.substr(0, state.find(' ')));
}

std::string SlurmCommands::program(const char* name) const {
  if (settings_.command_prefix.empty()) return name;
  return settings_.command_prefix + "/" + name;
}

std::uint64_t SlurmCommands::submit(const std::string& script_path) const {
  const auto r = run_child({program("sbatch"), "--parsable", script_path}, kCommandTimeout);
  if (!r.ok()) throw command_failed("sbatch " + script_path, r);
  const auto id = parse_sbatch_id(r.out);
  if (!id) throw std::runtime_error("sbatch printed no job id: " + first_line(r.out));
  return *id;
}

std::map<std::uint64_t, SlurmQueueEntry> SlurmCommands::queue(
    const std::vector<std::uint64_t>& ids) const {
  if (ids.empty()) return {};
  std::string list;
  for (const auto id : ids) list += (list.empty() ? "" : ",") + std::to_string(id);
  // -t all: a job that ended a moment ago is still listed, with its final state.
  const auto r = run_child({program("squeue"), "-h", "-t", "all", "-o", "%i %T %j", "-j", list},
                           kCommandTimeout);
  // squeue fails when one of the ids is unknown to it (purged): ask the rest one by one then.
  if (!r.ok() && r.err.find("Invalid job id") == std::string::npos)
    throw command_failed("squeue", r);
  if (r.ok()) return parse_squeue(r.out);
  std::map<std::uint64_t, SlurmQueueEntry> states;
  for (const auto id : ids) {
    if (const auto record = show(id)) states[id] = {record->state, record->name};
  }
  return states;
}

std::optional<SlurmJobRecord> SlurmCommands::show(std::uint64_t id) const {
  const auto r =
      run_child({program("scontrol"), "show", "job", "-o", std::to_string(id)}, kCommandTimeout);
  if (!r.ok()) {
    if (r.err.find("Invalid job id") != std::string::npos) return std::nullopt;
    throw command_failed("scontrol show job " + std::to_string(id), r);
  }
  return parse_scontrol_job(r.out);
}

void SlurmCommands::cancel(std::uint64_t id) const {
  const auto r = run_child({program("scancel"), std::to_string(id)}, kCommandTimeout);
  if (!r.ok()) throw command_failed("scancel " + std::to_string(id), r);
}

}  // namespace meniscus::daemon
