#include "study_row.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace meniscus::cli {

std::string study_number(double v) {
  return std::isfinite(v) ? fmt::format("{:.6g}", v) : "";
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
                            : accuracy::ParetoPoint{kUnknown, kUnknown});
  const std::vector<bool> front = accuracy::pareto_front(points);
  for (std::size_t k = 0; k < rows.size(); ++k) rows[k].pareto = front[k];
}

}  // namespace meniscus::cli
