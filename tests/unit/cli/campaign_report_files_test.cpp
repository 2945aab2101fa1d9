// The files of `meniscus campaign report` without a daemon: the hand-built campaign of
// tests/unit/campaign/campaign_status.hpp written into a folder, each figure's CSV holding its
// cells' and experiments' rows, cohesion.csv the fitted table; PNG and SVG when gnuplot is here.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "campaign_report_files.hpp"
#include "campaign_status_fixture.hpp"
#include "meniscus/common/atomic_file.hpp"

namespace meniscus::cli {
namespace {

namespace fs = std::filesystem;

bool gnuplot_installed() {
  return std::system("command -v gnuplot >/dev/null 2>&1") == 0;
}

std::vector<std::string> lines_of(const fs::path& path) {
  const auto text = read_whole_file(path);
  EXPECT_TRUE(text) << path;
  std::vector<std::string> lines;
  std::istringstream in(text.value_or(""));
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::size_t rows_starting(const std::vector<std::string>& lines, const std::string& prefix) {
  std::size_t count = 0;
  for (const auto& line : lines) count += line.rfind(prefix, 0) == 0 ? 1 : 0;
  return count;
}

std::vector<std::string> cells_of(const std::string& line) {
  std::vector<std::string> cells;
  std::istringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

class CampaignReportFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("meniscus-campaign-report-" + std::to_string(std::random_device{}()));
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(CampaignReportFilesTest, WritesEveryFigureAndTheCohesionTable) {
  const auto experiments = campaign::testing::example_experiments();
  const campaign::CampaignReport report =
      campaign::campaign_report(campaign::testing::example_status(), experiments);
  const bool plot = gnuplot_installed();
  // Without gnuplot the scripts are still written; `true` stands in for the plotter.
  const auto written = write_campaign_report(dir_, report, plot ? "gnuplot" : "true");
  EXPECT_EQ(written.size(), 4u * 4u + 1u);  // csv, gp, png, svg per figure; cohesion.csv

  // Fig. 6a: 8 done cells in 4 series, 3 experiment points (2 at P* = 2, 1 dry).
  const auto fig6a = lines_of(dir_ / "fig6a.csv");
  EXPECT_EQ(fig6a.front(), "series,kind,x,y,y_err");
  EXPECT_EQ(fig6a.size(), 1u + 8u + 3u);
  EXPECT_EQ(rows_starting(fig6a, "\"simulation P* = 2, liquid content = 0.03\",points,"), 2u);
  EXPECT_EQ(rows_starting(fig6a, "\"experiment P* = 2, liquid content = 0.03\",points,"), 2u);
  EXPECT_EQ(rows_starting(fig6a, "simulation P* = dry,points,"), 2u);
  EXPECT_EQ(rows_starting(fig6a, "experiment P* = dry,points,0.001,0.27,0.01"), 1u);
  EXPECT_EQ(lines_of(dir_ / "fig6b.csv").size(), 1u + 8u + 3u);

  // Fig. 8: mu*_0 of P* = 1, 2, 4, the 40-point Eq. 9 line, the lowest-I experiment.
  const auto fig8 = lines_of(dir_ / "fig8.csv");
  EXPECT_EQ(rows_starting(fig8, "simulation liquid content = 0.03,points,"), 3u);
  EXPECT_EQ(rows_starting(fig8, "\"Eq. 9 fit, liquid content = 0.03\",line,"), 40u);
  EXPECT_EQ(rows_starting(fig8, "experiment liquid content = 0.03,points,"), 1u);
  // Fig. 9: the fitted C* and Rumpf's, one liquid content each.
  const auto fig9 = lines_of(dir_ / "fig9.csv");
  EXPECT_EQ(fig9.size(), 3u);
  EXPECT_EQ(rows_starting(fig9, "C* (Eq. 9 fit),points,0.03,"), 1u);
  EXPECT_EQ(rows_starting(fig9, "Rumpf mu_d Z phi / pi (Eq. 10),line,0.03,"), 1u);

  // cohesion.csv: mu_MC = 0.25 +- 0.0223607, C* = 0.3 +- 0.0565685 over 2 P*, Rumpf 0.3370774
  // (the arithmetic is in tests/unit/campaign/campaign_report_test.cpp).
  const auto cohesion = lines_of(dir_ / "cohesion.csv");
  ASSERT_EQ(cohesion.size(), 2u);
  EXPECT_EQ(cohesion[0],
            "liquid_content,reduced_pressures,mu_mc,mu_mc_err,cohesion,cohesion_err,"
            "solid_fraction,solid_fraction_err,dry_friction,dry_friction_err,rumpf_cohesion,"
            "rumpf_cohesion_err,note");
  const auto row = cells_of(cohesion[1]);
  ASSERT_EQ(row.size(), 13u);
  EXPECT_EQ(row[0], "0.03");
  EXPECT_EQ(row[1], "2");
  EXPECT_NEAR(std::stod(row[2]), 0.25, 1e-9);
  EXPECT_NEAR(std::stod(row[3]), 0.0223607, 1e-7);
  EXPECT_NEAR(std::stod(row[4]), 0.3, 1e-9);
  EXPECT_NEAR(std::stod(row[5]), 0.0565685, 1e-7);
  EXPECT_NEAR(std::stod(row[8]), 0.28, 1e-12);
  EXPECT_NEAR(std::stod(row[10]), 0.3370774, 1e-7);
  EXPECT_EQ(row[12], "");

  for (const char* name : {"fig6a", "fig6b", "fig8", "fig9"}) {
    EXPECT_TRUE(fs::exists(dir_ / (std::string(name) + ".gp"))) << name;
    if (!plot) continue;  // nothing drew the pictures
    EXPECT_GT(fs::file_size(dir_ / (std::string(name) + ".png")), 0u) << name;
    EXPECT_GT(fs::file_size(dir_ / (std::string(name) + ".svg")), 0u) << name;
  }
}

TEST(CampaignReportText, TheTableSaysWhereRumpfsInputsComeFrom) {
  const campaign::CampaignReport report =
      campaign::campaign_report(campaign::testing::example_status(), {});
  const std::string text = cohesion_text(report, 6.2);
  EXPECT_NE(text.find("0.2500 ± 0.0224"), std::string::npos) << text;  // mu_MC
  EXPECT_NE(text.find("0.3000 ± 0.0566"), std::string::npos) << text;  // C*
  EXPECT_NE(text.find("0.3371 ± 0.0061"), std::string::npos) << text;  // Rumpf
  EXPECT_NE(text.find("Z = 6.2"), std::string::npos) << text;
  EXPECT_NE(text.find("mu_d = 0.2800 ± 0.0050"), std::string::npos) << text;
}

}  // namespace
}  // namespace meniscus::cli
