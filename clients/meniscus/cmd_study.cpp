// `meniscus study accuracy --scene S [--vary FIELD=v1,v2,...]... [--reference FIELD=v]...
//  [--out DIR] [--threads N] [--via-daemon] [--store-model [--model-name N]] [--api EP]`: runs each
//  configuration (one knob at a
// time around the scene) locally one after the other, or as meniscusd jobs submitted at once,
// measures its error against a reference and writes DIR/study.csv (also printed as a table),
// DIR/<knob>.png/.svg and DIR/pareto.png/.svg (mu_eff error against CPU time, with the CSV behind
// each), DIR/model.json (the cost and error model fitted from the rows) and each run's files in
// DIR/runs/<label>/. A run already there with status ok and the same scene is reused, so an
// interrupted study resumes. --store-model pushes the fitted model into meniscusd (--api) once
// every configuration has finished.
#include <fmt/format.h>
#include <google/protobuf/util/message_differencer.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <thread>

#include "client_common.hpp"
#include "meniscus/accuracy/model.hpp"
#include "meniscus/accuracy/study.hpp"
#include "meniscus/common/error.hpp"
#include "meniscus/proto/json.hpp"
#include "meniscus/runner/output.hpp"
#include "meniscus/runner/runner.hpp"
#include "meniscus/runner/series.hpp"
#include "meniscus/scene/derive.hpp"
#include "meniscus/scene/scene_io.hpp"
#include "model_push.hpp"
#include "subcommands.hpp"

extern char** environ;

namespace meniscus::cli {
namespace {

namespace fs = std::filesystem;
constexpr const char* kName = "meniscus study accuracy";
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct StudyArgs {
  std::string scene;
  std::vector<std::string> vary;
  std::vector<std::string> reference;
  std::string out = "study-out";
  int threads = 1;
  bool via_daemon = false;
  bool store_model = false;
  std::string model_name;  // with --store-model; default "study <out>"
  ApiOptions api;          // with --via-daemon or --store-model
};

// One configuration's measurement and what the study derives from it.
struct StudyRow {
  accuracy::StudyConfiguration configuration;
  v1::Summary summary;
  double kappa = kNaN;
  bool ok = false;
  bool is_reference = false;
  accuracy::ErrorVsReference error{kNaN, kNaN, kNaN, kNaN};
  bool pareto = false;
};

std::string number(double v) {
  return std::isfinite(v) ? fmt::format("{:.6g}", v) : "";
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

// ---- running or reusing one configuration ----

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
  return fmt::format("N {}, strain {}, timestep fraction {}, {}", c.particles(), number(c.strain()),
                     number(c.timestep_fraction()),
                     c.has_stiffness_level() ? "stiffness level " + number(c.stiffness_level())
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
  write_text(p.dir / "scene.json", scene::scene_to_json(c.scene) + "\n");
}

void finish_run(const accuracy::StudyConfiguration& c, const Pending& p, const v1::Summary& summary,
                const std::vector<runner::SeriesRow>& series) {
  if (!series.empty()) {
    std::ofstream csv(p.dir / "timeseries.csv");
    runner::write_series_csv(csv, series);
  }
  write_text(p.dir / "summary.json", runner::summary_to_json(summary) + "\n");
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

bool is_final(const v1::Job& job) {
  return job.state() == v1::JOB_STATE_DONE || job.state() == v1::JOB_STATE_FAILED ||
         job.state() == v1::JOB_STATE_CANCELLED;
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
      if (!is_final(state)) {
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

// ---- rows: errors against the reference and the Pareto front ----

std::vector<StudyRow> measure_all(const accuracy::StudyPlan& plan, const fs::path& out,
                                  const StudyArgs& args) {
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
  if (args.via_daemon)
    run_via_daemon(rows, pending, args.api);
  else
    for (const Pending& p : pending) run_locally(rows[p.row], p, args.threads);
  for (StudyRow& row : rows) row.ok = row.summary.status() == "ok";
  return rows;
}

void compare_with_reference(std::vector<StudyRow>& rows) {
  const auto ref = std::find_if(rows.begin(), rows.end(), [](auto& r) { return r.is_reference; });
  if (ref == rows.end() || !ref->ok) return;  // no reference: errors stay unknown (empty)
  for (StudyRow& row : rows)
    if (row.ok)
      row.error = accuracy::error_vs_reference(row.summary, ref->summary, row.is_reference);
}

void mark_pareto(std::vector<StudyRow>& rows) {
  std::vector<accuracy::ParetoPoint> points;
  for (const StudyRow& row : rows)
    points.push_back(row.ok ? accuracy::ParetoPoint{row.summary.cpu_s(), row.error.mu_eff_combined}
                            : accuracy::ParetoPoint{kNaN, kNaN});
  const std::vector<bool> front = accuracy::pareto_front(points);
  for (std::size_t k = 0; k < rows.size(); ++k) rows[k].pareto = front[k];
}

// ---- the table (CSV and terminal) ----

const std::vector<std::string>& table_header() {
  static const std::vector<std::string> header{"label",
                                               "knob",
                                               "value",
                                               "particles",
                                               "strain",
                                               "timestep_fraction",
                                               "stiffness_level",
                                               "kappa",
                                               "cpu_s",
                                               "wall_s",
                                               "mu_eff",
                                               "mu_eff_err",
                                               "solid_fraction",
                                               "solid_fraction_err",
                                               "mu_eff_error_vs_reference",
                                               "mu_eff_error_combined",
                                               "solid_fraction_error_vs_reference",
                                               "solid_fraction_error_combined",
                                               "pareto",
                                               "reference",
                                               "status"};
  return header;
}

std::vector<std::string> table_cells(const StudyRow& row) {
  const v1::Configuration& c = row.configuration.configuration;
  const v1::Summary& s = row.summary;
  auto measured = [&](double v) { return row.ok ? number(v) : std::string(); };
  return {row.configuration.label,
          row.configuration.knob,
          row.configuration.value,
          std::to_string(c.particles()),
          number(c.strain()),
          number(c.timestep_fraction()),
          c.has_stiffness_level() ? number(c.stiffness_level()) : "",
          number(row.kappa),
          measured(s.cpu_s()),
          measured(s.wall_s()),
          measured(s.mu_eff()),
          measured(s.mu_eff_err()),
          measured(s.solid_fraction()),
          measured(s.solid_fraction_err()),
          number(row.error.mu_eff),
          number(row.error.mu_eff_combined),
          number(row.error.solid_fraction),
          number(row.error.solid_fraction_combined),
          row.pareto ? "1" : "0",
          row.is_reference ? "1" : "0",
          s.status()};
}

// CSV cells never hold commas or quotes (labels are file names, statuses are cleaned).
std::string csv_cell(std::string text) {
  std::replace(text.begin(), text.end(), ',', ';');
  std::replace(text.begin(), text.end(), '"', '\'');
  std::replace(text.begin(), text.end(), '\n', ' ');
  return text;
}

std::string study_csv(const std::vector<StudyRow>& rows) {
  std::string csv;
  auto line = [&](const std::vector<std::string>& cells) {
    for (std::size_t k = 0; k < cells.size(); ++k) csv += (k ? "," : "") + csv_cell(cells[k]);
    csv += "\n";
  };
  line(table_header());
  for (const StudyRow& row : rows) line(table_cells(row));
  return csv;
}

void print_table(std::ostream& out, const std::vector<StudyRow>& rows) {
  std::vector<std::vector<std::string>> lines{table_header()};
  for (const StudyRow& row : rows) lines.push_back(table_cells(row));
  std::vector<std::size_t> width(table_header().size(), 0);
  for (const auto& cells : lines)
    for (std::size_t k = 0; k < cells.size(); ++k) width[k] = std::max(width[k], cells[k].size());
  for (const auto& cells : lines) {
    std::string text;
    for (std::size_t k = 0; k < cells.size(); ++k) {
      // Names left-aligned, numbers right-aligned.
      const bool text_column = k < 3 || k + 1 == cells.size();
      text += text_column ? fmt::format("{:<{}}", cells[k], width[k])
                          : fmt::format("{:>{}}", cells[k], width[k]);
      if (k + 1 < cells.size()) text += "  ";
    }
    out << text.substr(0, text.find_last_not_of(' ') + 1) << "\n";
  }
}

// ---- figures: mu_eff error against CPU time, log-log ----

struct PlotPoint {
  double cpu_s = 0;
  double error = 0;
  std::string label;
};

struct Figure {
  std::string name;  // file stem
  std::string title;
  std::string points_title;
  std::vector<PlotPoint> points;
  std::vector<PlotPoint> front;  // sorted by CPU time
};

bool plottable(const StudyRow& row) {
  return row.ok && row.summary.cpu_s() > 0 && row.error.mu_eff_combined > 0 &&
         std::isfinite(row.error.mu_eff_combined);
}

std::vector<PlotPoint> pareto_line(const std::vector<StudyRow>& rows) {
  std::vector<PlotPoint> front;
  for (const StudyRow& row : rows)
    if (row.pareto && plottable(row))
      front.push_back({row.summary.cpu_s(), row.error.mu_eff_combined, row.configuration.label});
  std::sort(front.begin(), front.end(), [](auto& a, auto& b) { return a.cpu_s < b.cpu_s; });
  return front;
}

// One knob's figure: its configurations and the base, labelled with that knob's value.
Figure knob_figure(const std::vector<StudyRow>& rows, accuracy::Knob knob) {
  Figure f{accuracy::knob_name(knob),
           "mu_eff error against CPU time: " + accuracy::knob_field(knob),
           accuracy::knob_field(knob),
           {},
           pareto_line(rows)};
  for (const StudyRow& row : rows) {
    const auto& c = row.configuration;
    if ((c.knob == f.name || c.knob == "base") && plottable(row))
      f.points.push_back({row.summary.cpu_s(), row.error.mu_eff_combined,
                          accuracy::value_text(accuracy::setting_of(c.scene, knob))});
  }
  return f;
}

Figure pareto_figure(const std::vector<StudyRow>& rows) {
  Figure f{"pareto",
           "mu_eff error against CPU time: all configurations",
           "configurations",
           {},
           pareto_line(rows)};
  for (const StudyRow& row : rows)
    if (plottable(row))
      f.points.push_back({row.summary.cpu_s(), row.error.mu_eff_combined, row.configuration.label});
  return f;
}

std::string figure_csv(const Figure& f) {
  std::string csv = "series,label,cpu_s,mu_eff_error_combined\n";
  for (const auto& p : f.points)
    csv += fmt::format("points,{},{},{}\n", csv_cell(p.label), number(p.cpu_s), number(p.error));
  for (const auto& p : f.front)
    csv +=
        fmt::format("pareto_front,{},{},{}\n", csv_cell(p.label), number(p.cpu_s), number(p.error));
  return csv;
}

std::string data_block(const std::string& name, const std::vector<PlotPoint>& points) {
  std::string block = "$" + name + " << EOD\n";
  for (const auto& p : points)
    block += fmt::format("{} {} \"{}\"\n", number(p.cpu_s), number(p.error), csv_cell(p.label));
  return block + "EOD\n";
}

std::string plot_command(const Figure& f) {
  if (f.points.empty())
    return "unset logscale\nset label 1 \"no measured error (did the reference run fail?)\" at "
           "graph 0.5, 0.5 center\nset xrange [0:1]\nset yrange [0:1]\nplot -1 notitle\n";
  std::string plot = "plot ";
  if (!f.front.empty())
    plot +=
        "$front using 1:2 with lines linewidth 2 linecolor rgb \"#999999\" title \"Pareto "
        "front\", ";
  plot += "$points using 1:2 with points pointtype 7 pointsize 1.3 title \"" + f.points_title +
          "\", $points using 1:2:3 with labels offset char 1,char 0.8 left notitle\n";
  return plot;
}

std::string gnuplot_script(const Figure& f, const fs::path& png, const fs::path& svg) {
  std::string s = "# Generated by `meniscus study accuracy`: " + f.title + "\n";
  s += data_block("points", f.points) + data_block("front", f.front);
  s += "set title \"" + f.title +
       "\"\nset xlabel \"CPU time (s)\"\n"
       "set ylabel \"mu_eff error vs reference (|difference| and standard errors in "
       "quadrature)\"\nset logscale xy\nset grid\nset key top right box opaque\n"
       "set offsets graph 0.1, graph 0.25, graph 0.1, graph 0.1\n";
  const std::string plot = plot_command(f);
  s += "set terminal pngcairo noenhanced size 960,680 font \"Sans,11\"\nset output \"" +
       png.string() + "\"\n" + plot + "set output\n";
  s += "set terminal svg noenhanced size 960,680 dynamic font \"Sans,11\"\nset output \"" +
       svg.string() + "\"\n" + plot + "set output\n";
  return s;
}

// gnuplot without a shell, so that no path is misread.
void run_gnuplot(const fs::path& script) {
  const std::string program = "gnuplot", script_text = script.string();
  std::vector<char*> argv{const_cast<char*>(program.c_str()),
                          const_cast<char*>(script_text.c_str()), nullptr};
  pid_t pid = 0;
  if (posix_spawnp(&pid, program.c_str(), nullptr, nullptr, argv.data(), environ) != 0)
    throw std::runtime_error("cannot start gnuplot (install gnuplot-nox: deploy/install-deps.sh)");
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("gnuplot failed on " + script_text);
}

void write_figure(const fs::path& out, const Figure& f) {
  write_text(out / (f.name + ".csv"), figure_csv(f));
  const fs::path script = out / (f.name + ".gp");
  write_text(script, gnuplot_script(f, out / (f.name + ".png"), out / (f.name + ".svg")));
  run_gnuplot(script);
}

// ---- the fitted model ----

std::string today() {
  const std::time_t now = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d", std::localtime(&now));
  return text;
}

v1::CostAndErrorModel fitted_model(const std::vector<StudyRow>& rows, const std::string& scene) {
  const v1::CostAndErrorModel defaults = accuracy::default_model();
  std::vector<accuracy::FitRow> fit_rows;
  std::optional<accuracy::FitRow> reference;
  for (const StudyRow& row : rows) {
    if (!row.ok) continue;
    fit_rows.push_back(accuracy::fit_row(row.configuration, row.summary, row.error, defaults));
    if (row.is_reference) reference = fit_rows.back();
  }
  const std::string source = fmt::format(
      "fitted by meniscus study accuracy on {} from {} configurations of {}; terms the study "
      "could not resolve keep the shipped defaults",
      today(), fit_rows.size(), scene);
  if (fit_rows.empty()) {
    v1::CostAndErrorModel model = defaults;
    model.set_source(source + " (no configuration finished: all defaults)");
    return model;
  }
  return accuracy::fit_model(fit_rows, reference.value_or(fit_rows.front()), source);
}

// ---- the command ----

struct StudyInput {
  accuracy::StudyPlan plan;
  std::vector<accuracy::Knob> knobs;  // varied, in the order given
};

StudyInput read_input(const StudyArgs& args) {
  const v1::Scene scene = scene::load_scene_file(args.scene);
  StudyInput input;
  std::vector<accuracy::VarySpec> vary;
  for (const std::string& spec : args.vary) {
    vary.push_back(accuracy::parse_vary(spec));
    input.knobs.push_back(vary.back().knob);
  }
  std::vector<accuracy::KnobSetting> reference;
  for (const std::string& spec : args.reference) reference.push_back(accuracy::parse_setting(spec));
  try {
    input.plan = accuracy::plan_study(scene, vary, reference);
  } catch (const InputError& e) {
    // The planner's complaints are about the scene or a value given for it.
    throw InputError(e.field().rfind("--", 0) == 0 ? "" : args.scene + " with --vary/--reference",
                     e.what());
  }
  return input;
}

int study(const StudyArgs& args) {
  const StudyInput input = read_input(args);
  const fs::path out = args.out;
  // Fail before the runs, not after them, when the model could not be stored.
  if (args.store_model && !args.via_daemon) make_client(args.api).ping();
  fs::create_directories(out / "runs");
  std::cerr << fmt::format("study: {} configurations; reference: {}\n",
                           input.plan.configurations.size(), input.plan.reference_explanation);

  std::vector<StudyRow> rows = measure_all(input.plan, out, args);
  compare_with_reference(rows);
  mark_pareto(rows);

  write_text(out / "study.csv", study_csv(rows));
  print_table(std::cout, rows);
  const v1::CostAndErrorModel model = fitted_model(rows, args.scene);
  write_text(out / "model.json", accuracy::model_to_json(model) + "\n");
  try {
    for (accuracy::Knob knob : input.knobs) write_figure(out, knob_figure(rows, knob));
    write_figure(out, pareto_figure(rows));
  } catch (const std::runtime_error& e) {
    std::cerr << kName << ": figures: " << e.what() << "\n";
    return 1;
  }
  std::cerr << fmt::format("study: wrote {} (study.csv, model.json, figures, runs/)\n",
                           out.string());
  const bool all_ok = std::all_of(rows.begin(), rows.end(), [](auto& r) { return r.ok; });
  if (args.store_model) {
    // A fit missing configurations would replace the daemon's model with partial coefficients.
    if (!all_ok) {
      std::cerr << kName
                << ": not every configuration finished: model.json not stored in meniscusd\n";
    } else {
      bus::Client client = make_client(args.api);
      ModelToPush push{model,
                       args.model_name.empty() ? "study " + out.string() : args.model_name,
                       fs::absolute(out).lexically_normal().string(),
                       {args.scene}};
      std::cerr << "study: " << pushed_text(push_model(client, push)) << "\n";
    }
  }
  return all_ok ? 0 : 3;
}

}  // namespace

void register_study(CLI::App& app, Context& context) {
  CLI::App* group = app.add_subcommand("study", "studies over many runs");
  group->require_subcommand(1);
  auto args = std::make_shared<StudyArgs>();
  CLI::App* cmd = group->add_subcommand(
      "accuracy",
      "run a scene one knob at a time, measure each configuration's error against a reference "
      "and its CPU time; table, Pareto figures and a fitted cost and error model");
  cmd->add_option("--scene", args->scene, "the base scene (protobuf JSON)")->required();
  cmd->add_option("--vary", args->vary,
                  "FIELD=v1,v2,... (repeatable); FIELD: grains.count, run.strain, "
                  "run.timestep_fraction, material.stiffness_level (values may be `real`)");
  cmd->add_option("--reference", args->reference,
                  "FIELD=value (repeatable): the reference configuration (default: the most "
                  "accurate value of each varied knob)");
  cmd->add_option("--out", args->out, "output folder")->capture_default_str();
  cmd->add_option("--threads", args->threads, "threads for each run's force computation")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cmd->add_flag("--via-daemon", args->via_daemon,
                "submit the configurations to meniscusd as jobs (all at once) instead of running "
                "them here one after the other");
  auto* store = cmd->add_flag("--store-model", args->store_model,
                              "push the fitted model.json into meniscusd at the end (as `meniscus "
                              "model push`): accuracy-targeted scenes are then resolved with it");
  cmd->add_option("--model-name", args->model_name,
                  "with --store-model: the name to list the model by (default: study <out>)")
      ->needs(store);
  add_api_options(*cmd, args->api);
  // Bad input exits 2 with one line; an unreachable daemon 1.
  cmd->callback([args, &context] {
    context.exit_code = run_client_command("study accuracy", [&] { return study(*args); });
  });
}

}  // namespace meniscus::cli
