#include "study_model.hpp"

#include <fmt/format.h>

#include <ctime>
#include <optional>

#include "meniscus/accuracy/model.hpp"

namespace meniscus::cli {
namespace {

std::string today() {
  const std::time_t now = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d", std::localtime(&now));
  return text;
}

}  // namespace

v1::CostAndErrorModel fitted_model(const std::vector<StudyRow>& rows, const std::string& scene) {
  const v1::CostAndErrorModel defaults = accuracy::default_model();
  std::vector<accuracy::FitRow> fit_rows;
  std::optional<accuracy::FitRow> reference;
  for (const StudyRow& row : rows) {
    if (!row.ok) continue;
    fit_rows.push_back(accuracy::fit_row(row.configuration, row.summary, row.error, defaults));
    if (row.is_reference) reference = fit_rows.back();
  }
  const std::string source = fmt::format(
      "fitted by meniscus study accuracy on {} from {} configurations of {}; terms the study "
      "could not resolve keep the shipped defaults",
      today(), fit_rows.size(), scene);
  if (fit_rows.empty()) {
    v1::CostAndErrorModel model = defaults;
    model.set_source(source + " (no configuration finished: all defaults)");
    return model;
  }
  return accuracy::fit_model(fit_rows, reference.value_or(fit_rows.front()), source);
}

}  // namespace meniscus::cli
