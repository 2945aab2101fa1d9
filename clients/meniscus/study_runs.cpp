#include "study_runs.hpp"

#include <fmt/format.h>
#include <google/protobuf/util/message_differencer.h>

#include <chrono>
#include <iostream>
#include <optional>
#include <sstream>
#include <thread>

#include "meniscus/accuracy/model.hpp"
#include "meniscus/common/atomic_file.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/proto/json.hpp"
#include "meniscus/runner/output.hpp"
#include "meniscus/runner/runner.hpp"
#include "meniscus/runner/series.hpp"
#include "meniscus/scene/derive.hpp"
#include "meniscus/scene/scene_io.hpp"

namespace meniscus::cli {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path) {
  return read_whole_file(path).value_or("");
}

// The summary of an earlier run of the same scene that finished ok, if DIR has one.
std::optional<v1::Summary> reusable_summary(const fs::path& dir, const v1::Scene& scene) {
  if (!fs::exists(dir / "summary.json") || !fs::exists(dir / "scene.json")) return std::nullopt;
  try {
    const v1::Scene earlier = scene::parse_scene_json(read_text(dir / "scene.json"));
    if (!google::protobuf::util::MessageDifferencer::Equals(earlier, scene)) return std::nullopt;
  } catch (const InputError&) {
    return std::nullopt;
  }
  v1::Summary summary;
  if (!proto::from_json(read_text(dir / "summary.json"), summary, proto::UnknownFields::kIgnored)
           .ok() ||
      summary.status() != "ok")
    return std::nullopt;
  return summary;
}

std::string configuration_text(const v1::Configuration& c) {
  return fmt::format("N {}, strain {}, timestep fraction {}, {}", c.particles(),
                     study_number(c.strain()), study_number(c.timestep_fraction()),
                     c.has_stiffness_level()
                         ? "stiffness level " + study_number(c.stiffness_level())
                         : std::string("real stiffness"));
}

// A configuration still to measure: where its files go and how it is named on stderr.
struct Pending {
  std::size_t row = 0;
  fs::path dir;
  std::string counter;  // "[2/5]"
};

// Leaves the scene beside the run, so that a later study can tell whether it may reuse it.
void start_run(const accuracy::StudyConfiguration& c, const Pending& p, const std::string& how) {
  const auto predicted = accuracy::predict(c.scene, accuracy::default_model());
  std::cerr << fmt::format("study {} {}: {} {} (predicted ~{:.3g} s of CPU)\n", p.counter, c.label,
                           how, configuration_text(c.configuration), predicted.cpu_s);
  fs::create_directories(p.dir);
  fs::remove(p.dir / "summary.json");  // a stale summary must not pass for this scene's
  write_file_atomically(p.dir / "scene.json", scene::scene_to_json(c.scene) + "\n");
}

void finish_run(const accuracy::StudyConfiguration& c, const Pending& p, const v1::Summary& summary,
                const std::vector<runner::SeriesRow>& series) {
  if (!series.empty()) {
    std::ostringstream csv;
    runner::write_series_csv(csv, series);
    write_file_atomically(p.dir / "timeseries.csv", csv.str());
  }
  write_file_atomically(p.dir / "summary.json", runner::summary_to_json(summary) + "\n");
  if (summary.status() == "ok")
    std::cerr << fmt::format(
        "study {} {}: done, {:.3g} s of CPU, mu_eff {:.4f} +- {:.4f}, phi {:.4f} +- {:.4f}\n",
        p.counter, c.label, summary.cpu_s(), summary.mu_eff(), summary.mu_eff_err(),
        summary.solid_fraction(), summary.solid_fraction_err());
  else
    std::cerr << fmt::format("study {} {}: {}\n", p.counter, c.label, summary.status());
}

void run_locally(StudyRow& row, const Pending& p, int threads) {
  start_run(row.configuration, p, "running");
  runner::RunOptions options;
  options.threads = threads;
  std::vector<runner::SeriesRow> series;
  try {
    runner::RunResult result = runner::run_scene(row.configuration.scene, options);
    row.summary = result.summary;
    series = std::move(result.series);
  } catch (const NumericalError& e) {
    row.summary.set_status(std::string("numerical failure: ") + e.what());
  }
  finish_run(row.configuration, p, row.summary, series);
}

// Submits every pending configuration at once (the daemon's workers share them out), then polls
// until each job ends and fetches its summary and series.
void run_via_daemon(std::vector<StudyRow>& rows, const std::vector<Pending>& pending,
                    const ApiOptions& api) {
  bus::Client client = make_client(api);
  std::vector<std::pair<Pending, std::uint64_t>> jobs;
  for (const Pending& p : pending) {
    const StudyRow& row = rows[p.row];
    v1::SubmitJob request;
    *request.mutable_scene() = row.configuration.scene;
    request.set_name("study " + row.configuration.label);
    request.add_tags("study-accuracy");
    const std::uint64_t id = client.submit_job(request).job().id();
    start_run(row.configuration, p, fmt::format("submitted as job {}:", id));
    jobs.emplace_back(p, id);
  }
  while (!jobs.empty()) {
    std::this_thread::sleep_for(std::chrono::seconds(1));
    for (auto job = jobs.begin(); job != jobs.end();) {
      const v1::Job state = client.get_job(job->second);
      if (!is_final(state.state())) {
        ++job;
        continue;
      }
      StudyRow& row = rows[job->first.row];
      std::vector<runner::SeriesRow> series;
      if (state.state() == v1::JOB_STATE_DONE) {
        const v1::GetResultReply result = client.get_result(job->second, true);
        row.summary = result.summary();
        for (const auto& point : result.series()) series.push_back(runner::series_row(point));
      } else {
        row.summary.set_status(fmt::format("job {} {}: {}", job->second,
                                           v1::JobState_Name(state.state()), state.message()));
      }
      finish_run(row.configuration, job->first, row.summary, series);
      job = jobs.erase(job);
    }
  }
}

}  // namespace

std::vector<StudyRow> measure_all(const accuracy::StudyPlan& plan, const fs::path& out,
                                  const StudyRunOptions& options) {
  std::vector<StudyRow> rows;
  std::vector<Pending> pending;
  const std::size_t total = plan.configurations.size();
  for (std::size_t k = 0; k < total; ++k) {
    StudyRow row;
    row.configuration = plan.configurations[k];
    row.is_reference = k == plan.reference;
    row.kappa = scene::plan_run(row.configuration.scene, 1).kappa;
    const Pending p{k, out / "runs" / row.configuration.label,
                    fmt::format("[{}/{}]", k + 1, total)};
    if (auto earlier = reusable_summary(p.dir, row.configuration.scene)) {
      std::cerr << fmt::format("study {} {}: reused {} (status ok, same scene)\n", p.counter,
                               row.configuration.label, (p.dir / "summary.json").string());
      row.summary = *earlier;
    } else {
      pending.push_back(p);
    }
    rows.push_back(std::move(row));
  }
  if (options.via_daemon)
    run_via_daemon(rows, pending, options.api);
  else
    for (const Pending& p : pending) run_locally(rows[p.row], p, options.threads);
  for (StudyRow& row : rows) row.ok = row.summary.status() == "ok";
  return rows;
}

}  // namespace meniscus::cli
