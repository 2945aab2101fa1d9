#include "campaign_view.hpp"

#include <cstdio>
#include <nlohmann/json.hpp>

#include "meniscus/campaign/grid.hpp"
#include "meniscus/proto/json.hpp"

namespace meniscus::cli {
namespace {

using OrderedJson = nlohmann::ordered_json;

template <class Cells>
std::vector<const google::protobuf::Struct*> grids_of(const Cells& cells) {
  std::vector<const google::protobuf::Struct*> grids;
  for (const auto& cell : cells) grids.push_back(&cell.grid());
  return grids;
}

// The message as JSON whose objects keep protobuf's field order, each cell's grid rewritten in
// axis order (protobuf prints a Struct, a map, in no fixed order); with `lift`, each cell starts
// with its index (also when 0, which protobuf leaves out) and its grid values.
OrderedJson ordered(const google::protobuf::Message& message, const std::vector<std::string>& axes,
                    bool lift) {
  OrderedJson json = OrderedJson::parse(proto::to_json(message));
  for (OrderedJson& cell : json["cells"]) {
    OrderedJson grid = OrderedJson::object();
    for (const auto& axis : axes)
      if (cell["grid"].contains(axis)) grid[axis] = cell["grid"][axis];
    OrderedJson rebuilt = OrderedJson::object();
    if (lift) {
      rebuilt["index"] = cell.value("index", 0);
      for (const auto& [axis, value] : grid.items()) rebuilt[axis] = value;
    }
    for (auto& [key, value] : cell.items())
      if (!rebuilt.contains(key)) rebuilt[key] = key == "grid" ? grid : value;
    cell = std::move(rebuilt);
  }
  return json;
}

}  // namespace

std::string axis_value_text(const google::protobuf::Struct& grid, const std::string& axis) {
  const auto it = grid.fields().find(axis);
  if (it == grid.fields().end()) return "-";
  if (it->second.kind_case() == google::protobuf::Value::kStringValue)
    return it->second.string_value();
  char text[32];
  std::snprintf(text, sizeof text, "%g", it->second.number_value());
  return text;
}

std::string cpu_time_text(double cpu_s) {
  char text[64];
  std::snprintf(text, sizeof text, "%.4g CPU s (%.3g CPU h)", cpu_s, cpu_s / 3600);
  return text;
}

void print_quote_table(const v1::CampaignQuote& quote) {
  const std::vector<std::string> axes = campaign::grid_axes(grids_of(quote.cells()));
  std::printf("%5s", "cell");
  for (const auto& axis : axes) std::printf("  %16s", axis.c_str());
  std::printf("  %9s  %7s  %15s\n", "particles", "strain", "predicted_cpu_s");
  for (const auto& cell : quote.cells()) {
    std::printf("%5u", cell.index());
    for (const auto& axis : axes) std::printf("  %16s", axis_value_text(cell.grid(), axis).c_str());
    std::printf("  %9u  %7.3g  %15.4g", cell.quote().particles(), cell.quote().strain(),
                cell.predicted_cpu_s());
    if (cell.has_same_as()) std::printf("  (same scene as cell %u: no job)", cell.same_as());
    std::printf("\n");
  }
  std::printf("campaign %s: %zu cells, %u jobs, predicted %s\n", quote.name().c_str(),
              static_cast<std::size_t>(quote.cells_size()), quote.jobs(),
              cpu_time_text(quote.predicted_cpu_s()).c_str());
}

std::string status_line(const v1::CampaignStatus& status) {
  char text[400];
  std::snprintf(text, sizeof text,
                "campaign %llu '%s': %u/%u done, %u running, %u queued, %u failed, %u cancelled "
                "(%u reused); %.0f %% of the quoted %s, ETA %.0f s",
                static_cast<unsigned long long>(status.id()), status.name().c_str(), status.done(),
                status.cells_total(), status.running(), status.queued(), status.failed(),
                status.cancelled(), status.reused(), 100 * status.progress_fraction(),
                cpu_time_text(status.predicted_cpu_s()).c_str(), status.eta_s());
  return text;
}

void print_status_table(const v1::CampaignStatus& status) {
  const std::vector<std::string> axes = campaign::grid_axes(grids_of(status.cells()));
  std::printf("%5s", "cell");
  for (const auto& axis : axes) std::printf("  %16s", axis.c_str());
  std::printf("  %9s  %6s  %17s  %17s\n", "state", "job", "mu_eff", "solid_fraction");
  for (const auto& cell : status.cells()) {
    std::printf("%5u", cell.index());
    for (const auto& axis : axes) std::printf("  %16s", axis_value_text(cell.grid(), axis).c_str());
    std::printf("  %9s  %6llu", cell.state().c_str(), static_cast<unsigned long long>(cell.job()));
    if (cell.has_mu_eff())
      std::printf("  %8.4f ± %6.4f  %8.4f ± %6.4f", cell.mu_eff(), cell.mu_eff_err(),
                  cell.solid_fraction(), cell.solid_fraction_err());
    else if (cell.state() == "running")
      std::printf("  %16.0f%%", 100 * cell.progress_fraction());
    if (cell.reused()) std::printf("  (reused)");
    if (!cell.message().empty()) std::printf("  %s", cell.message().c_str());
    std::printf("\n");
  }
  std::printf("%s\n", status_line(status).c_str());
}

std::string quote_json(const v1::CampaignQuote& quote) {
  return ordered(quote, campaign::grid_axes(grids_of(quote.cells())), false).dump();
}

std::string status_json(const v1::CampaignStatus& status) {
  return ordered(status, campaign::grid_axes(grids_of(status.cells())), true).dump();
}

}  // namespace meniscus::cli
