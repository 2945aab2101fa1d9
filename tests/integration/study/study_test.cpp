// `meniscus study accuracy` on dry-quick with two grain counts and a short strain: the CSV rows,
// the figures (PNG and SVG, non-empty), the Pareto column, model.json, and a second call that
// reuses the finished runs instead of running them again.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "../daemon/daemon_harness.hpp"
#include "meniscus/accuracy/model.hpp"
#include "meniscus/proto/json.hpp"
#include "meniscus/scene/scene_io.hpp"

namespace meniscus {
namespace {

namespace fs = std::filesystem;

using testing::read_text;

std::vector<std::string> split(const std::string& line, char separator) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, separator)) cells.push_back(cell);
  if (!line.empty() && line.back() == separator) cells.push_back("");
  return cells;
}

// study.csv as one map per row, keyed by the header.
std::vector<std::map<std::string, std::string>> read_csv(const fs::path& path) {
  std::istringstream in(read_text(path));
  std::string line;
  std::getline(in, line);
  const auto header = split(line, ',');
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const auto cells = split(line, ',');
    EXPECT_EQ(cells.size(), header.size()) << line;
    std::map<std::string, std::string> row;
    for (std::size_t k = 0; k < header.size() && k < cells.size(); ++k) row[header[k]] = cells[k];
    rows.push_back(row);
  }
  return rows;
}

class StudyAccuracy : public ::testing::Test {
 protected:
  void SetUp() override {
    v1::Scene scene = testing::example_scene("dry-quick.json");
    scene.mutable_run()->set_strain(1.5);
    scene_path_ = testing::write_scene(dir_.path() / "dry-short.json", scene);
    out_ = dir_.path() / "study";
  }
  testing::CommandResult study(std::vector<std::string> extra = {}) {
    std::vector<std::string> args{
        "study", "accuracy",   "--scene", scene_path_.string(), "--vary", "grains.count=250,500",
        "--out", out_.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return testing::run_cli(args);
  }
  testing::TempDir dir_;
  fs::path scene_path_;
  fs::path out_;
};

TEST_F(StudyAccuracy, TinyStudyWritesTableFiguresAndModel) {
  const auto first = study();
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const auto rows = read_csv(out_ / "study.csv");
  ASSERT_EQ(rows.size(), 2u);  // 500 is the base; the reference is the base too (largest N)
  EXPECT_EQ(rows[0].at("label"), "base");
  EXPECT_EQ(rows[0].at("particles"), "500");
  EXPECT_EQ(rows[0].at("reference"), "1");
  EXPECT_EQ(rows[0].at("mu_eff_error_vs_reference"), "0");
  EXPECT_EQ(rows[1].at("label"), "particles-250");
  EXPECT_EQ(rows[1].at("knob"), "particles");
  EXPECT_EQ(rows[1].at("value"), "250");
  EXPECT_EQ(rows[1].at("particles"), "250");
  EXPECT_EQ(rows[1].at("strain"), "1.5");
  EXPECT_EQ(rows[1].at("stiffness_level"), "10000");
  for (const auto& row : rows) {
    EXPECT_EQ(row.at("status"), "ok");
    EXPECT_GT(std::stod(row.at("cpu_s")), 0);
    EXPECT_GT(std::stod(row.at("mu_eff")), 0);
    EXPECT_GT(std::stod(row.at("mu_eff_error_combined")), 0);
    EXPECT_TRUE(row.at("pareto") == "0" || row.at("pareto") == "1");
  }
  // The cheaper run is on the front unless the dearer one is also more accurate (combined error
  // includes its standard error); the reference has the smallest error, so it always is.
  EXPECT_EQ(rows[0].at("pareto"), "1");
  const bool cheaper = std::stod(rows[1].at("cpu_s")) < std::stod(rows[0].at("cpu_s"));
  const bool worse = std::stod(rows[1].at("mu_eff_error_combined")) >
                     std::stod(rows[0].at("mu_eff_error_combined"));
  EXPECT_EQ(rows[1].at("pareto"), cheaper || !worse ? "1" : "0");

  for (const char* stem : {"particles", "pareto"}) {
    for (const char* ext : {".png", ".svg", ".csv"}) {
      const fs::path file = out_ / (std::string(stem) + ext);
      ASSERT_TRUE(fs::exists(file)) << file;
      EXPECT_GT(fs::file_size(file), 100u) << file;
    }
  }
  EXPECT_NE(read_text(out_ / "pareto.csv").find("points,particles-250,"), std::string::npos);
  EXPECT_NE(read_text(out_ / "particles.csv").find("points,250,"), std::string::npos);
  for (const char* label : {"base", "particles-250"}) {
    EXPECT_TRUE(fs::exists(out_ / "runs" / label / "summary.json")) << label;
    EXPECT_TRUE(fs::exists(out_ / "runs" / label / "timeseries.csv")) << label;
  }
  const v1::CostAndErrorModel model =
      accuracy::model_from_json(read_text(out_ / "model.json"), "model.json");
  EXPECT_GT(model.cpu_s_per_particle_step(), 0);
  EXPECT_GT(model.mu_eff().statistics(), 0);
  EXPECT_NE(model.source().find("study"), std::string::npos);
  // The terminal table has the header and one line per configuration.
  EXPECT_NE(first.out.find("particles-250"), std::string::npos);
  EXPECT_NE(first.out.find("mu_eff_error_vs_reference"), std::string::npos);

  // Interrupted or not, a second call reuses what finished and gives the same table.
  const std::string csv = read_text(out_ / "study.csv");
  const auto second = study();
  ASSERT_EQ(second.exit_code, 0) << second.err;
  EXPECT_NE(second.err.find("reused"), std::string::npos) << second.err;
  EXPECT_EQ(read_text(out_ / "study.csv"), csv);
}

TEST_F(StudyAccuracy, BadInputExitsTwoWithOneLine) {
  const auto bad_vary =
      testing::run_cli({"study", "accuracy", "--scene", scene_path_.string(), "--vary",
                        "grains.count=250,lots", "--out", out_.string()});
  EXPECT_EQ(bad_vary.exit_code, 2);
  EXPECT_NE(bad_vary.err.find("'lots'"), std::string::npos) << bad_vary.err;
  const auto bad_field = testing::run_cli(
      {"study", "accuracy", "--scene", scene_path_.string(), "--vary", "grains.colour=1"});
  EXPECT_EQ(bad_field.exit_code, 2);
  EXPECT_NE(bad_field.err.find("grains.colour"), std::string::npos) << bad_field.err;
  const auto missing = testing::run_cli({"study", "accuracy", "--scene", "/nonexistent.json"});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("/nonexistent.json"), std::string::npos) << missing.err;
  EXPECT_FALSE(fs::exists(out_ / "study.csv"));
}

// The same configurations as meniscusd jobs: same rows, the runs' files fetched from the daemon,
// and the fitted model stored in the daemon (--store-model).
TEST_F(StudyAccuracy, ViaDaemonSubmitsEachConfiguration) {
  testing::TempDir daemon_dir;
  testing::Daemon daemon(daemon_dir.path());
  daemon.start();
  const auto result =
      study({"--via-daemon", "--store-model", "--model-name", "tiny study", "--api", daemon.api()});
  ASSERT_EQ(result.exit_code, 0) << result.err << daemon.log();
  EXPECT_NE(result.err.find("submitted as job"), std::string::npos) << result.err;
  const auto rows = read_csv(out_ / "study.csv");
  ASSERT_EQ(rows.size(), 2u);
  for (const auto& row : rows) {
    EXPECT_EQ(row.at("status"), "ok");
    EXPECT_GT(std::stod(row.at("cpu_s")), 0);
    EXPECT_GT(fs::file_size(out_ / "runs" / row.at("label") / "timeseries.csv"), 100u);
  }
  EXPECT_EQ(rows[0].at("pareto"), "1");
  EXPECT_GT(fs::file_size(out_ / "pareto.png"), 100u);

  EXPECT_NE(result.err.find("model 1 (tiny study) stored in meniscusd"), std::string::npos)
      << result.err;
  const auto listed = testing::run_cli({"model", "list", "--json", "--api", daemon.api()});
  ASSERT_EQ(listed.exit_code, 0) << listed.err;
  v1::ListAccuracyModelsReply models;
  ASSERT_TRUE(proto::from_json(listed.out, models, proto::UnknownFields::kRejected).ok())
      << listed.out;
  ASSERT_EQ(models.models_size(), 1);
  const v1::StoredAccuracyModel& stored = models.models(0);
  EXPECT_EQ(stored.name(), "tiny study");
  EXPECT_TRUE(stored.active());
  ASSERT_EQ(stored.fitted_on_size(), 1);
  EXPECT_EQ(stored.fitted_on(0), scene_path_.string());
  EXPECT_EQ(stored.origin(), fs::absolute(out_).lexically_normal().string());
  const v1::CostAndErrorModel written =
      accuracy::model_from_json(read_text(out_ / "model.json"), "model.json");
  EXPECT_EQ(stored.model().SerializeAsString(), written.SerializeAsString());
  EXPECT_EQ(daemon.terminate(), 0);
}

TEST_F(StudyAccuracy, ViaDaemonWithoutDaemonFailsWithOneLine) {
  const auto result =
      study({"--via-daemon", "--api", "tcp://127.0.0.1:" + std::to_string(testing::free_port()),
             "--timeout", "0.5"});
  EXPECT_EQ(result.exit_code, 1) << result.err;
  EXPECT_NE(result.err.find("meniscus study accuracy: "), std::string::npos) << result.err;
}

}  // namespace
}  // namespace meniscus
