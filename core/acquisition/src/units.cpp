#include "meniscus/acquisition/units.hpp"

#include <array>
#include <numbers>
#include <utility>

#include "enum_table.hpp"
#include "text/cells.hpp"

namespace meniscus::acquisition {
namespace {

constexpr double pi = std::numbers::pi;

struct KnownUnit {
  std::string_view canonical;
  Dimension dimension;
  double scale;
  double offset;
};

// Canonical spellings (see canonical_unit): micro is 'u', any product sign is '.', degrees are
// "deg". Case matters: mPa is not MPa.
constexpr std::array known_units{
    KnownUnit{"1", Dimension::dimensionless, 1.0, 0.0},
    KnownUnit{"-", Dimension::dimensionless, 1.0, 0.0},
    KnownUnit{"%", Dimension::dimensionless, 1e-2, 0.0},
    KnownUnit{"s", Dimension::time, 1.0, 0.0},
    KnownUnit{"sec", Dimension::time, 1.0, 0.0},
    KnownUnit{"ms", Dimension::time, 1e-3, 0.0},
    KnownUnit{"min", Dimension::time, 60.0, 0.0},
    KnownUnit{"h", Dimension::time, 3600.0, 0.0},
    KnownUnit{"N.m", Dimension::torque, 1.0, 0.0},
    KnownUnit{"Nm", Dimension::torque, 1.0, 0.0},
    KnownUnit{"mN.m", Dimension::torque, 1e-3, 0.0},
    KnownUnit{"mNm", Dimension::torque, 1e-3, 0.0},
    KnownUnit{"uN.m", Dimension::torque, 1e-6, 0.0},
    KnownUnit{"uNm", Dimension::torque, 1e-6, 0.0},
    KnownUnit{"nN.m", Dimension::torque, 1e-9, 0.0},
    KnownUnit{"nNm", Dimension::torque, 1e-9, 0.0},
    KnownUnit{"N", Dimension::force, 1.0, 0.0},
    KnownUnit{"kN", Dimension::force, 1e3, 0.0},
    KnownUnit{"mN", Dimension::force, 1e-3, 0.0},
    KnownUnit{"uN", Dimension::force, 1e-6, 0.0},
    KnownUnit{"m", Dimension::length, 1.0, 0.0},
    KnownUnit{"cm", Dimension::length, 1e-2, 0.0},
    KnownUnit{"mm", Dimension::length, 1e-3, 0.0},
    KnownUnit{"um", Dimension::length, 1e-6, 0.0},
    KnownUnit{"nm", Dimension::length, 1e-9, 0.0},
    KnownUnit{"rad", Dimension::angle, 1.0, 0.0},
    KnownUnit{"mrad", Dimension::angle, 1e-3, 0.0},
    KnownUnit{"urad", Dimension::angle, 1e-6, 0.0},
    KnownUnit{"deg", Dimension::angle, pi / 180.0, 0.0},
    KnownUnit{"rad/s", Dimension::angular_speed, 1.0, 0.0},
    KnownUnit{"rad.s-1", Dimension::angular_speed, 1.0, 0.0},
    KnownUnit{"mrad/s", Dimension::angular_speed, 1e-3, 0.0},
    KnownUnit{"deg/s", Dimension::angular_speed, pi / 180.0, 0.0},
    KnownUnit{"1/s", Dimension::rate, 1.0, 0.0},
    KnownUnit{"/s", Dimension::rate, 1.0, 0.0},
    KnownUnit{"s-1", Dimension::rate, 1.0, 0.0},
    KnownUnit{"Hz", Dimension::rate, 1.0, 0.0},
    KnownUnit{"1/min", Dimension::rate, 1.0 / 60.0, 0.0},
    KnownUnit{"/min", Dimension::rate, 1.0 / 60.0, 0.0},
    KnownUnit{"min-1", Dimension::rate, 1.0 / 60.0, 0.0},
    KnownUnit{"rpm", Dimension::rate, 1.0 / 60.0, 0.0},
    KnownUnit{"U/min", Dimension::rate, 1.0 / 60.0, 0.0},  // German "Umdrehungen pro Minute"
    KnownUnit{"Pa", Dimension::pressure, 1.0, 0.0},
    KnownUnit{"mPa", Dimension::pressure, 1e-3, 0.0},
    KnownUnit{"kPa", Dimension::pressure, 1e3, 0.0},
    KnownUnit{"MPa", Dimension::pressure, 1e6, 0.0},
    KnownUnit{"Pa.s", Dimension::viscosity, 1.0, 0.0},
    KnownUnit{"mPa.s", Dimension::viscosity, 1e-3, 0.0},
    KnownUnit{"kPa.s", Dimension::viscosity, 1e3, 0.0},
    KnownUnit{"cP", Dimension::viscosity, 1e-3, 0.0},
    KnownUnit{"P", Dimension::viscosity, 0.1, 0.0},
    KnownUnit{"K", Dimension::temperature, 1.0, 0.0},
    KnownUnit{"degC", Dimension::temperature, 1.0, 273.15},
    KnownUnit{"degF", Dimension::temperature, 5.0 / 9.0, 273.15 - 32.0 * 5.0 / 9.0},
};

constexpr std::pair<Dimension, std::string_view> si_units[] = {
    {Dimension::dimensionless, "1"},
    {Dimension::time, "s"},
    {Dimension::torque, "N m"},
    {Dimension::force, "N"},
    {Dimension::length, "m"},
    {Dimension::angle, "rad"},
    {Dimension::angular_speed, "rad/s"},
    {Dimension::rate, "1/s"},
    {Dimension::pressure, "Pa"},
    {Dimension::viscosity, "Pa s"},
    {Dimension::temperature, "K"},
};

// The dimension of each measured channel; the text channels and Channel::other have none.
constexpr std::pair<Channel, Dimension> channel_dimensions[] = {
    {Channel::time, Dimension::time},
    {Channel::step_time, Dimension::time},
    {Channel::torque, Dimension::torque},
    {Channel::normal_force, Dimension::force},
    {Channel::gap, Dimension::length},
    {Channel::rotation_speed, Dimension::angular_speed},
    {Channel::angular_velocity, Dimension::angular_speed},
    {Channel::angular_frequency, Dimension::angular_speed},
    {Channel::deflection_angle, Dimension::angle},
    {Channel::temperature, Dimension::temperature},
    {Channel::shear_rate, Dimension::rate},
    {Channel::shear_stress, Dimension::pressure},
    {Channel::normal_stress, Dimension::pressure},
    {Channel::viscosity, Dimension::viscosity},
    {Channel::strain, Dimension::dimensionless},
    {Channel::point_number, Dimension::dimensionless},
};

std::string_view si_unit_of(Dimension dimension) {
  return lookup(si_units, dimension).value_or("");
}

void replace_all(std::string& text, std::string_view from, std::string_view to) {
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
}

std::string canonical_unit(std::string_view unit) {
  unit = text::trim(unit);
  if (unit.size() >= 2 && ((unit.front() == '[' && unit.back() == ']') ||
                           (unit.front() == '(' && unit.back() == ')'))) {
    unit = text::trim(unit.substr(1, unit.size() - 2));
  }
  std::string s(unit);
  // Mojibake of UTF-8 read as Windows-1252 (Â·, Âµ, Â°), then the signs themselves.
  constexpr std::pair<std::string_view, std::string_view> replacements[] = {
      {"\xC3\x82\xC2\xB7", "."},
      {"\xC3\x82\xC2\xB5", "u"},
      {"\xC3\x82\xC2\xB0", "deg"},
      {"\xC2\xB5", "u"},
      {"\xCE\xBC", "u"},
      {"\xC2\xB7", "."},
      {"\xE2\x88\x91", "."},
      {"\xE2\x8B\x85", "."},
      {"\xE2\x80\xA2", "."},
      {"\xC2\xA0", "."},
      {"*", "."},
      {" ", "."},
      {"\xE2\x84\x83", "degC"},
      {"\xC2\xB0", "deg"},
      {"\xC2\xBA", "deg"},
      {"\xC2\xB9", "1"},
      {"\xC2\xB2", "2"},
      {"\xC2\xB3", "3"},
      {"\xE2\x81\xBB", "-"},
      {"^", ""},
  };
  for (const auto& [from, to] : replacements) replace_all(s, from, to);
  replace_all(s, "..", ".");
  replace_all(s, "deg.", "deg");  // "° C"
  return s;
}

bool is_rotation(Channel channel) {
  return channel == Channel::rotation_speed || channel == Channel::angular_velocity ||
         channel == Channel::angular_frequency;
}

bool fits(Channel channel, Dimension dimension) {
  const std::optional<Dimension> expected = lookup(channel_dimensions, channel);
  if (!expected) return true;  // text and uninterpreted columns take any unit
  // A rotation may be written as a revolution rate (1/min, rpm): unit_for_channel converts it.
  return dimension == *expected || (is_rotation(channel) && dimension == Dimension::rate);
}

}  // namespace

std::optional<UnitConversion> parse_unit(std::string_view unit) {
  const std::string canonical = canonical_unit(unit);
  for (const KnownUnit& known : known_units) {
    if (known.canonical == canonical) {
      return UnitConversion{known.dimension, known.scale, known.offset,
                            std::string(si_unit_of(known.dimension))};
    }
  }
  return std::nullopt;
}

std::optional<UnitConversion> unit_for_channel(Channel channel, std::string_view unit) {
  std::optional<UnitConversion> conversion = parse_unit(unit);
  if (!conversion || !fits(channel, conversion->dimension)) return std::nullopt;
  if (is_rotation(channel) && conversion->dimension == Dimension::rate) {
    // 1/min, rpm, 1/s, Hz on a rotation channel count revolutions: one is 2 pi rad.
    conversion->dimension = Dimension::angular_speed;
    conversion->scale *= 2.0 * pi;
    conversion->si_unit = "rad/s";
  }
  return conversion;
}

std::string_view si_unit_of(Channel channel) {
  const std::optional<Dimension> dimension = lookup(channel_dimensions, channel);
  return dimension ? si_unit_of(*dimension) : "";
}

}  // namespace meniscus::acquisition
