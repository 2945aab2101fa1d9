#include "formats/header_gap.hpp"

#include "meniscus/acquisition/units.hpp"
#include "number_style.hpp"
#include "text/cells.hpp"

namespace meniscus::acquisition {

std::optional<double> length_in_metres(std::string_view value_and_unit) {
  value_and_unit = text::trim(value_and_unit);
  std::size_t split = 0;
  while (split < value_and_unit.size() &&
         std::string_view("0123456789.,+-eE").find(value_and_unit[split]) !=
             std::string_view::npos) {
    ++split;
  }
  const ParsedNumber number = parse_number(value_and_unit.substr(0, split), '.');
  const auto unit = parse_unit(value_and_unit.substr(split));
  if (number.kind != NumberParse::value || !unit || unit->dimension != Dimension::length) {
    return std::nullopt;
  }
  return number.value * unit->scale;
}

std::optional<double> measuring_system_gap(std::string_view measuring_system) {
  const std::size_t open = measuring_system.find("[d=");
  if (open == std::string_view::npos) return std::nullopt;
  const std::size_t close = measuring_system.find(']', open);
  if (close == std::string_view::npos) return std::nullopt;
  return length_in_metres(measuring_system.substr(open + 3, close - open - 3));
}

}  // namespace meniscus::acquisition
