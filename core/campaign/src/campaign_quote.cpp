#include "meniscus/campaign/campaign_quote.hpp"

#include <algorithm>
#include <map>

#include "meniscus/accuracy/choose.hpp"
#include "meniscus/campaign/scene_key.hpp"
#include "meniscus/common/error.hpp"

namespace meniscus::campaign {
namespace {

accuracy::Resolved resolve(const v1::Scene& scene, const v1::CostAndErrorModel& model) {
  if (scene.has_accuracy()) return accuracy::resolve_accuracy(scene, model);
  return {scene, accuracy::quote_scene(scene, model)};
}

}  // namespace

std::vector<PricedCell> price_cells(const std::vector<Cell>& cells,
                                    const v1::CostAndErrorModel& model) {
  std::vector<PricedCell> priced;
  for (const Cell& cell : cells) {
    accuracy::Resolved resolved;
    try {
      resolved = resolve(cell.scene, model);
    } catch (const InputError& e) {
      throw InputError("cell " + std::to_string(cell.index) + " (" + cell_label(cell.grid) + ")",
                       e.what());
    }
    PricedCell out;
    out.resolved = std::move(resolved.scene);
    v1::CampaignCellQuote& q = out.quote;
    q.set_index(cell.index);
    *q.mutable_grid() = cell.grid;
    q.set_scene_key(scene_key(out.resolved));
    q.set_predicted_cpu_s(resolved.quote.predicted_cpu_s());
    *q.mutable_quote() = std::move(resolved.quote);
    priced.push_back(std::move(out));
  }
  mark_same_scenes(priced);
  return priced;
}

void mark_same_scenes(std::vector<PricedCell>& cells) {
  std::map<std::string, std::uint32_t> first_with_key;
  for (PricedCell& cell : cells) {
    v1::CampaignCellQuote& q = cell.quote;
    const auto [first, inserted] = first_with_key.emplace(q.scene_key(), q.index());
    if (!inserted) q.set_same_as(first->second);
  }
}

v1::CampaignQuote quote_campaign(const std::string& name, const std::vector<PricedCell>& cells) {
  v1::CampaignQuote quote;
  quote.set_name(name);
  double total = 0;
  std::uint32_t jobs = 0;
  for (const PricedCell& cell : cells) {
    *quote.add_cells() = cell.quote;
    if (cell.quote.has_same_as()) continue;
    ++jobs;
    total += cell.quote.predicted_cpu_s();
  }
  quote.set_jobs(jobs);
  quote.set_predicted_cpu_s(total);
  for (const std::uint32_t index : cheapest_first(quote)) quote.add_cheapest_first(index);
  return quote;
}

std::vector<std::uint32_t> cheapest_first(const v1::CampaignQuote& quote) {
  std::vector<const v1::CampaignCellQuote*> jobs;
  for (const auto& cell : quote.cells())
    if (!cell.has_same_as()) jobs.push_back(&cell);
  std::sort(jobs.begin(), jobs.end(), [](const auto* a, const auto* b) {
    return std::pair(a->predicted_cpu_s(), a->index()) <
           std::pair(b->predicted_cpu_s(), b->index());
  });
  std::vector<std::uint32_t> order;
  for (const auto* cell : jobs) order.push_back(cell->index());
  return order;
}

}  // namespace meniscus::campaign
