#pragma once
// GET /api/twin/figures: the numbers behind the twin's figures (core/twin's report_figures over
// select_for_report, as `meniscus report` draws them, with the simulations' points too) as JSON.
// Parameters: run_id, material, liquid_content (ReportFilter).
#include <string>

#include "query_fields.hpp"

namespace meniscus::daemon {

// {"experiments": N, "simulations": N, "comparisons": N, "figures": [{"name", "title",
// "x_label", "y_label", "log_x", "series": [{"label", "line", "x", "y", "y_err"}]}]}.
// Reads `db_path` on a connection of its own. Throws Refusal naming a bad parameter.
std::string twin_figures_json(const std::string& db_path, const QueryParams& params);

}  // namespace meniscus::daemon
