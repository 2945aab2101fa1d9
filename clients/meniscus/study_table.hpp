#pragma once
// The table of `meniscus study accuracy`, one line per configuration: as study.csv and as
// aligned columns on the terminal.
#include <ostream>
#include <string>
#include <vector>

#include "study_row.hpp"

namespace meniscus::cli {

std::string study_csv(const std::vector<StudyRow>& rows);
void print_table(std::ostream& out, const std::vector<StudyRow>& rows);

}  // namespace meniscus::cli
