#pragma once
// The state of a campaign cell, written as its public name in CampaignCell.state and in
// `meniscus campaign status --json`.
#include <optional>
#include <string_view>

namespace meniscus::campaign {

enum class CellState { kQueued, kRunning, kDone, kFailed, kCancelled };

std::string_view cell_state_name(CellState state);  // "queued", "running", ...
std::optional<CellState> parse_cell_state(std::string_view name);

}  // namespace meniscus::campaign
