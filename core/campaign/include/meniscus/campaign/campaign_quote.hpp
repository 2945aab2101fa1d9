#pragma once
// What a campaign will cost before anything runs: every cell priced by core/accuracy (the
// configuration its target chooses, or its own knobs), cells whose resolved scenes are the same
// (one reuse key) run one job and are priced once, and the order the jobs should run in.
#include <cstdint>
#include <vector>

#include "meniscus/campaign/grid.hpp"
#include "meniscus/v1/accuracy.pb.h"
#include "meniscus/v1/campaign.pb.h"

namespace meniscus::campaign {

struct PricedCell {
  v1::Scene resolved;  // the scene that runs: accuracy target resolved into knobs
  v1::CampaignCellQuote quote;
};

// Throws InputError("cell N (I = ..., P* = ...)", the planner's or the chooser's message) for a
// cell that cannot run or whose target no configuration meets.
std::vector<PricedCell> price_cells(const std::vector<Cell>& cells,
                                    const v1::CostAndErrorModel& model);

// Sets `same_as` on every cell whose scene_key an earlier cell (in the vector's order) has.
void mark_same_scenes(std::vector<PricedCell>& cells);

// jobs and predicted_cpu_s count each reuse key once; cheapest_first filled.
v1::CampaignQuote quote_campaign(const std::string& name, const std::vector<PricedCell>& cells);

// The cells that run a job (not `same_as` another), cheapest quoted CPU first, ties in grid order:
// results arrive as early as they can.
std::vector<std::uint32_t> cheapest_first(const v1::CampaignQuote& quote);

}  // namespace meniscus::campaign
