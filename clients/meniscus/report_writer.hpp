#pragma once
// Writes the report's files for figure data (twin/report_data.hpp): per figure NAME.csv (the
// plotted values), NAME.gp (the gnuplot script, data inline), NAME.png and NAME.svg (gnuplot's
// pngcairo and svg terminals); then index.html showing them and comparisons.csv.
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "meniscus/twin/report_data.hpp"
#include "meniscus/v1/twin.pb.h"

namespace meniscus::cli {

struct ReportFiles {
  std::vector<std::filesystem::path> written;
  std::filesystem::path index;
};

// Throws std::runtime_error when gnuplot is missing or fails on a script.
ReportFiles write_report(const std::filesystem::path& out_dir,
                         std::span<const twin::FigureData> figures,
                         std::span<const v1::Comparison> comparisons, const std::string& heading,
                         const std::string& gnuplot = "gnuplot");

// The CSV of one figure: series,kind,x,y,y_err (kind: points or line).
std::string figure_csv(const twin::FigureData& figure);
std::string gnuplot_script(const twin::FigureData& figure, const std::filesystem::path& png,
                           const std::filesystem::path& svg);

}  // namespace meniscus::cli
