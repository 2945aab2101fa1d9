#pragma once
// What `meniscus campaign report` writes and prints from a campaign's report numbers
// (core/campaign/campaign_report.hpp): each figure through the report writer (NAME.csv, .gp, .png,
// .svg) and the cohesion table as cohesion.csv and as text.
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "meniscus/campaign/campaign_report.hpp"

namespace meniscus::cli {

// Creates OUT_DIR; returns the files written. Throws std::runtime_error when a file cannot be
// written or gnuplot fails.
std::vector<std::filesystem::path> write_campaign_report(const std::filesystem::path& out_dir,
                                                         const campaign::CampaignReport& report,
                                                         const std::string& gnuplot = "gnuplot");

// One row per liquid content: liquid_content, reduced_pressures (P* in the fit), mu_mc,
// mu_mc_err, cohesion, cohesion_err, solid_fraction, solid_fraction_err, dry_friction,
// dry_friction_err, rumpf_cohesion, rumpf_cohesion_err, note. Absent values are empty cells.
std::string cohesion_csv(std::span<const campaign::CohesionRow> rows);

// The same table for a terminal, with a line saying where Rumpf's mu_d and Z come from.
std::string cohesion_text(const campaign::CampaignReport& report, double coordination);

}  // namespace meniscus::cli
