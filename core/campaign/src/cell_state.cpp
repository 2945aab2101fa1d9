#include "meniscus/campaign/cell_state.hpp"

#include <array>
#include <utility>

namespace meniscus::campaign {
namespace {

constexpr std::array<std::pair<CellState, std::string_view>, 5> kNames = {{
    {CellState::kQueued, "queued"},
    {CellState::kRunning, "running"},
    {CellState::kDone, "done"},
    {CellState::kFailed, "failed"},
    {CellState::kCancelled, "cancelled"},
}};

}  // namespace

std::string_view cell_state_name(CellState state) {
  for (const auto& [s, name] : kNames)
    if (s == state) return name;
  return "queued";
}

std::optional<CellState> parse_cell_state(std::string_view name) {
  for (const auto& [s, n] : kNames)
    if (n == name) return s;
  return std::nullopt;
}

}  // namespace meniscus::campaign
