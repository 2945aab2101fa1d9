#pragma once
// One configuration of `meniscus study accuracy`: its measurement and what the study derives
// from it (the error against the reference, membership of the Pareto front).
#include <limits>
#include <string>
#include <vector>

#include "meniscus/accuracy/study.hpp"
#include "meniscus/v1/result.pb.h"

namespace meniscus::cli {

inline constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();

struct StudyRow {
  accuracy::StudyConfiguration configuration;
  v1::Summary summary;
  double kappa = kUnknown;
  bool ok = false;
  bool is_reference = false;
  accuracy::ErrorVsReference error{kUnknown, kUnknown, kUnknown, kUnknown};
  bool pareto = false;
};

// The study's numbers in its table, figures and messages: 6 significant digits, empty when
// unknown.
std::string study_number(double v);

// Errors stay unknown when the reference did not finish.
void compare_with_reference(std::vector<StudyRow>& rows);
void mark_pareto(std::vector<StudyRow>& rows);

}  // namespace meniscus::cli
