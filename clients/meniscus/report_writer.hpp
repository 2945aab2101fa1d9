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

// One figure's NAME.csv, NAME.gp, NAME.png and NAME.svg in OUT_DIR (which must exist), in that
// order. Throws std::runtime_error as write_report does.
std::vector<std::filesystem::path> write_figure(const std::filesystem::path& out_dir,
                                                const twin::FigureData& figure,
                                                const std::string& gnuplot = "gnuplot");

// A value as the report's CSV files write it: 10 significant digits.
std::string csv_number(double value);
// The CSV of one figure: series,kind,x,y,y_err (kind: points or line).
std::string figure_csv(const twin::FigureData& figure);
std::string gnuplot_script(const twin::FigureData& figure, const std::filesystem::path& png,
                           const std::filesystem::path& svg);

}  // namespace meniscus::cli
