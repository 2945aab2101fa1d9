// Statistics over a steady window: the pieces of steady_state.hpp put together.
#include "meniscus/rheology/steady_state.hpp"
#include "meniscus/common/error.hpp"

namespace meniscus::rheology {

Statistic window_statistic(std::span<const double> values, const SteadyWindow& window,
                           std::size_t blocks) {
  if (window.first >= window.last || window.last > values.size())
    throw InputError("window", "does not lie inside the series");
  return block_statistic(values.subspan(window.first, window.last - window.first), blocks);
}

std::optional<SteadyState> analyse_steady_state(
    std::span<const double> strain, const std::vector<std::span<const double>>& channels,
    const SteadyStateOptions& options) {
  const std::optional<SteadyWindow> window = find_steady_window(strain, channels, options);
  if (!window) return std::nullopt;
  SteadyState state{*window, {}};
  state.channels.reserve(channels.size());
  for (const auto& channel : channels)
    state.channels.push_back(window_statistic(channel, *window, options.blocks));
  return state;
}

}  // namespace meniscus::rheology
