#pragma once
// A constant gap written in a header: Rheoplus "PP15-SN58414; [d=1.5 mm]", TRIOS "1000 µm".
#include <optional>
#include <string_view>

namespace meniscus::acquisition {

// "1.5 mm", "1000 µm" -> metres; nullopt unless it is a number and a length unit.
std::optional<double> length_in_metres(std::string_view value_and_unit);

// The "d=..." inside the brackets of a Rheoplus measuring system.
std::optional<double> measuring_system_gap(std::string_view measuring_system);

}  // namespace meniscus::acquisition
