#include "twin_figures.hpp"

#include <nlohmann/json.hpp>

#include "../refusal.hpp"
#include "meniscus/storage/database.hpp"
#include "meniscus/storage/twin_store.hpp"
#include "meniscus/twin/report_data.hpp"
#include "meniscus/twin/report_selection.hpp"
#include "meniscus/twin/stored_points.hpp"

namespace meniscus::daemon {
namespace {

twin::ReportFilter filter_of(const QueryParams& params) {
  twin::ReportFilter filter;
  for (const auto& [name, value] : params) {
    if (name == "run_id") {
      filter.run_id = parse_unsigned(name, value);
    } else if (name == "material") {
      filter.material = value;
    } else if (name == "liquid_content") {
      filter.liquid_content = parse_finite(name, value);
    } else {
      throw Refusal(v1::Error::INVALID_ARGUMENT,
                    name + ": unknown parameter (known: run_id, material, liquid_content)", name);
    }
  }
  return filter;
}

nlohmann::json figure_json(const twin::FigureData& figure) {
  nlohmann::json series = nlohmann::json::array();
  for (const auto& s : figure.series)
    series.push_back(
        {{"label", s.label}, {"line", s.line}, {"x", s.x}, {"y", s.y}, {"y_err", s.y_err}});
  return {{"name", figure.name},       {"title", figure.title}, {"x_label", figure.x_label},
          {"y_label", figure.y_label}, {"log_x", figure.log_x}, {"series", std::move(series)}};
}

}  // namespace

std::string twin_figures_json(const std::string& db_path, const QueryParams& params) {
  const twin::ReportFilter filter = filter_of(params);
  storage::OpenOptions read_only;
  read_only.read_only = true;
  storage::Database db = storage::Database::open(db_path, read_only);
  storage::TwinStore store(db);
  const auto rows = store.steady_states({});
  const auto points = twin::steady_points(rows);
  const twin::ReportSelection selection =
      twin::select_for_report(points, store.comparisons(), filter);
  std::vector<twin::Comparison> compared;
  for (const auto& c : selection.comparisons) compared.push_back(twin::comparison_from_message(c));
  twin::ReportOptions options;
  options.simulation_points = true;
  nlohmann::json figures = nlohmann::json::array();
  for (const auto& figure :
       twin::report_figures(selection.experiments, selection.simulations, compared, options))
    figures.push_back(figure_json(figure));
  const nlohmann::json out = {{"experiments", selection.experiments.size()},
                              {"simulations", selection.simulations.size()},
                              {"comparisons", selection.comparisons.size()},
                              {"figures", std::move(figures)}};
  return out.dump();
}

}  // namespace meniscus::daemon
