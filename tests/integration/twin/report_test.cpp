// `meniscus report` on a database with known steady states: every figure in PNG and SVG,
// non-empty, and each CSV holding exactly the values its gnuplot script plots.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "../daemon/daemon_harness.hpp"
#include "meniscus/rheology/fits.hpp"
#include "meniscus/scene/scene_io.hpp"
#include "meniscus/storage/job_store.hpp"
#include "meniscus/storage/schema.hpp"
#include "meniscus/storage/twin_store.hpp"

namespace meniscus {
namespace {

namespace fs = std::filesystem;

using testing::read_text;

const char* kFigures[] = {"mu_eff_vs_inertial_number", "solid_fraction_vs_inertial_number",
                          "quasistatic_friction_vs_inverse_reduced_pressure",
                          "cohesion_vs_liquid_content", "predicted_vs_measured_friction"};

// A stored job's scene: 400 of the lab's beads, with the lab's liquid or dry.
v1::Scene lab_beads_scene(bool wet) {
  v1::Scene scene;
  scene.set_name(wet ? "wet" : "dry");
  auto& grains = *scene.mutable_grains();
  grains.set_count(400);
  grains.set_diameter_m(0.0005);
  grains.set_density_kg_m3(1050);
  scene.mutable_material()->set_friction(0.09);
  if (wet) {
    auto& capillary = *scene.mutable_effects()->mutable_capillary();
    capillary.set_surface_tension_n_m(0.0206);
    capillary.set_liquid_content(0.03);
  }
  return scene;
}

double mu_law(double i, double p_star) {
  return rheology::jop_friction(i, 0.25 + 0.3 / p_star, 0.7, 0.3);
}
double phi_law(double i) {
  return rheology::solid_fraction_law(i, 0.612, 0.25, 0.9);
}

// Experiments at P* = 2.4 and 4.8 (two runs), simulations at 4.8 and dry, one comparison.
void fill_database(const fs::path& path) {
  storage::Database db = storage::open_and_migrate(path.string());
  std::string sample = read_text(fs::path(MENISCUS_TEST_DATA_DIR) / "sample.json");
  std::int64_t run = 0;
  for (double p_star : {2.4, 4.8}) {
    db.prepare("INSERT INTO experiment_runs (sample_json, started_unix_ms) VALUES (?, 0)")
        .bind_all(sample)
        .run();
    run = db.last_insert_rowid();
    for (double i : {1e-4, 1e-3, 1e-2, 3e-2, 1e-1}) {
      db.prepare(
            "INSERT INTO steady_states (source, run_id, mu_eff, mu_eff_err, solid_fraction, "
            "solid_fraction_err, inertial_number, reduced_pressure, detected_unix_ms) "
            "VALUES ('experiment', ?, ?, 0.004, ?, 0.002, ?, ?, 0)")
          .bind_all(run, mu_law(i, p_star), phi_law(i), i, p_star)
          .run();
    }
  }
  int request = 0;
  for (const bool wet : {true, false}) {
    for (double i : {1e-3, 1e-2, 1e-1}) {
      storage::NewJob job;
      job.request_id = "r" + std::to_string(++request);
      job.client = "test";
      job.scene_json = scene::scene_to_json(lab_beads_scene(wet));
      const auto id = storage::JobStore(db).insert_job(job).job_id;
      v1::Summary s;
      s.set_status("ok");
      s.set_inertial_number(i);
      s.set_mu_eff(wet ? mu_law(i, 4.8) + 0.01 : mu_law(i, 1e9));
      s.set_mu_eff_err(0.005);
      s.set_solid_fraction(phi_law(i));
      s.set_solid_fraction_err(0.003);
      if (wet) s.set_reduced_pressure(4.8);
      storage::JobStore(db).store_result(id, s, {});
      storage::TwinStore(db).insert_simulation_steady_state(id, s);
    }
  }
  v1::Comparison c;
  c.set_run_id(static_cast<std::uint64_t>(run));
  c.set_block("3");
  c.set_experiment_steady_state_id(8);  // run 2, I = 1e-2
  c.set_inertial_number(1e-2);
  c.set_reduced_pressure(4.8);
  c.mutable_experiment()->set_mu_eff(mu_law(1e-2, 4.8));
  c.mutable_simulation()->set_mu_eff(mu_law(1e-2, 4.8) + 0.01);
  c.set_simulation_source("measured");
  c.set_job_id(2);
  storage::TwinStore(db).insert_comparison(c);
}

// The numbers of every datablock of a gnuplot script, as "x y err" lines.
std::multiset<std::string> plotted_rows(const std::string& script) {
  std::multiset<std::string> rows;
  std::istringstream in(script);
  std::string line;
  bool inside = false;
  while (std::getline(in, line)) {
    if (line.find("<< EOD") != std::string::npos) {
      inside = true;
    } else if (line == "EOD") {
      inside = false;
    } else if (inside) {
      rows.insert(line);
    }
  }
  return rows;
}

std::multiset<std::string> csv_rows(const std::string& csv) {
  std::multiset<std::string> rows;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    // series,kind,x,y,y_err -> "x y y_err"
    // Cells by RFC 4180: a quoted cell (a label holding a comma) may hold commas and "" quotes.
    std::vector<std::string> cells(1);
    bool quoted = false;
    for (std::size_t k = 0; k < line.size(); ++k) {
      const char c = line[k];
      if (c == '"' && quoted && k + 1 < line.size() && line[k + 1] == '"')
        cells.back() += line[++k];
      else if (c == '"')
        quoted = !quoted;
      else if (c == ',' && !quoted)
        cells.emplace_back();
      else
        cells.back() += c;
    }
    if (cells.size() == 5) rows.insert(cells[2] + " " + cells[3] + " " + cells[4]);
  }
  return rows;
}

TEST(Report, EveryFigureInPngAndSvgWithTheCsvOfItsValues) {
  testing::TempDir dir;
  const fs::path db = dir.path() / "meniscus.db";
  fill_database(db);
  const fs::path out = dir.path() / "report";
  const auto result = testing::run_cli({"report", "--db", db.string(), "--out", out.string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("index.html"), std::string::npos);
  for (const char* name : kFigures) {
    for (const char* ext : {".png", ".svg", ".csv", ".gp"}) {
      const fs::path file = out / (std::string(name) + ext);
      ASSERT_TRUE(fs::exists(file)) << file;
      EXPECT_GT(fs::file_size(file), 0u) << file;
    }
    const std::string csv = read_text(out / (std::string(name) + ".csv"));
    const auto plotted = plotted_rows(read_text(out / (std::string(name) + ".gp")));
    EXPECT_FALSE(plotted.empty()) << name << " plots nothing";
    EXPECT_EQ(csv_rows(csv), plotted) << name;
  }
  // The experiment's values are among the plotted ones.
  const std::string mu_csv = read_text(out / "mu_eff_vs_inertial_number.csv");
  char expected[64];
  std::snprintf(expected, sizeof expected, "0.01,%.10g,0.004", mu_law(1e-2, 4.8));
  EXPECT_NE(mu_csv.find(expected), std::string::npos) << mu_csv;
  const std::string index = read_text(out / "index.html");
  for (const char* name : kFigures)
    EXPECT_NE(index.find(std::string(name) + ".svg"), std::string::npos);
  EXPECT_NE(index.find("measured (job 2)"), std::string::npos);
  EXPECT_GT(fs::file_size(out / "comparisons.csv"), 0u);
}

TEST(Report, AnEmptyDatabaseStillGivesEveryFigure) {
  testing::TempDir dir;
  const fs::path db = dir.path() / "meniscus.db";
  storage::open_and_migrate(db.string());
  const fs::path out = dir.path() / "report";
  const auto result = testing::run_cli({"report", "--db", db.string(), "--out", out.string()});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  for (const char* name : kFigures) {
    EXPECT_GT(fs::file_size(out / (std::string(name) + ".png")), 0u);
    EXPECT_GT(fs::file_size(out / (std::string(name) + ".svg")), 0u);
  }
}

}  // namespace
}  // namespace meniscus
