#pragma once
// Units as written in rheometer exports, converted to SI: value_si = value * scale + offset.
// Units are always read from the file (units row or label), never assumed.
#include <optional>
#include <string>
#include <string_view>

#include "meniscus/acquisition/channel.hpp"

namespace meniscus::acquisition {

enum class Dimension {
  dimensionless,  // "1", "%", "-"
  time,
  torque,
  force,
  length,
  angle,
  angular_speed,  // rad/s
  rate,           // 1/s, 1/min, rpm, Hz: revolutions or events per unit time
  pressure,
  viscosity,
  temperature,
};

struct UnitConversion {
  Dimension dimension = Dimension::dimensionless;
  double scale = 1.0;
  double offset = 0.0;
  std::string si_unit;  // "N m", "rad/s", "Pa s", "K", "1"
};

// Parses a unit string, with or without its brackets or parentheses: "[mN·m]", "µNm", "Pa∑s",
// "1/min", "s-¹", "°C". Accepts U+00B5 and U+03BC for micro, U+00B7, U+2211, U+22C5, '.', '*'
// and a space as the product sign, and the usual mojibake of these. nullopt when unknown.
std::optional<UnitConversion> parse_unit(std::string_view unit);

// The conversion of `unit` for a column holding `channel`: checks the dimension fits the channel
// (a torque in [mm] is refused) and turns revolution rates into rad/s for rotation channels.
// nullopt when the unit is unknown or does not fit.
std::optional<UnitConversion> unit_for_channel(Channel channel, std::string_view unit);

// The SI unit a channel's values are given in ("N m" for torque); empty for text channels.
std::string_view si_unit_of(Channel channel);

}  // namespace meniscus::acquisition
