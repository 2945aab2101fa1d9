#pragma once
// The figures of `meniscus study accuracy`: mu_eff error against CPU time (log-log), one per
// varied knob (OUT/<knob>.png/.svg) and one of every configuration (OUT/pareto.png/.svg), each
// with the Pareto front, its CSV and its gnuplot script.
#include <filesystem>
#include <vector>

#include "meniscus/accuracy/study.hpp"
#include "study_row.hpp"

namespace meniscus::cli {

// Throws std::runtime_error when a file cannot be written or gnuplot fails.
void write_study_figures(const std::filesystem::path& out, const std::vector<StudyRow>& rows,
                         const std::vector<accuracy::Knob>& knobs);

}  // namespace meniscus::cli
