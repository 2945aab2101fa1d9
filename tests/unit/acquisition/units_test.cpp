// Units, channel labels and number styles: the vocabulary the parsers are built on.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "meniscus/acquisition/channel.hpp"
#include "meniscus/acquisition/units.hpp"
#include "number_style.hpp"

namespace acquisition = meniscus::acquisition;
using acquisition::Channel;

namespace {

double si(Channel channel, const char* unit, double value) {
  const auto conversion = acquisition::unit_for_channel(channel, unit);
  EXPECT_TRUE(conversion.has_value()) << unit;
  return conversion ? value * conversion->scale + conversion->offset : std::nan("");
}

}  // namespace

TEST(Units, TorqueInAnySpelling) {
  EXPECT_DOUBLE_EQ(si(Channel::torque, "[mN·m]", 2.0), 2e-3);
  EXPECT_DOUBLE_EQ(si(Channel::torque, "[\xC2\xB5N\xC2\xB7m]", 2.0), 2e-6);  // U+00B5
  EXPECT_DOUBLE_EQ(si(Channel::torque, "\xCE\xBCN\xC2\xB7m", 2.0), 2e-6);    // U+03BC
  EXPECT_DOUBLE_EQ(si(Channel::torque, "µNm", 2.0), 2e-6);
  EXPECT_DOUBLE_EQ(si(Channel::torque, "µN.m", 2.0), 2e-6);
  EXPECT_DOUBLE_EQ(si(Channel::torque, "uN m", 2.0), 2e-6);
  EXPECT_DOUBLE_EQ(si(Channel::torque, "(N m)", 2.0), 2.0);
  EXPECT_EQ(acquisition::unit_for_channel(Channel::torque, "N m")->si_unit, "N m");
}

TEST(Units, ViscositySpellingsAreOneUnit) {
  for (const char* unit : {"Pa·s", "Pa∑s", "Pa.s", "Pa s", "Pa\xE2\x8B\x85s"}) {
    EXPECT_DOUBLE_EQ(si(Channel::viscosity, unit, 3.0), 3.0) << unit;
  }
  EXPECT_DOUBLE_EQ(si(Channel::viscosity, "[mPa·s]", 3.0), 3e-3);
  EXPECT_DOUBLE_EQ(si(Channel::viscosity, "mPa∑s", 3.0), 3e-3);
}

TEST(Units, RotationAngleTimeStrainTemperature) {
  const double rpm = 2 * std::numbers::pi / 60;
  EXPECT_DOUBLE_EQ(si(Channel::rotation_speed, "[1/min]", 30.0), 30 * rpm);
  EXPECT_DOUBLE_EQ(si(Channel::rotation_speed, "rpm", 30.0), 30 * rpm);
  EXPECT_DOUBLE_EQ(si(Channel::rotation_speed, "min-¹", 30.0), 30 * rpm);
  EXPECT_DOUBLE_EQ(si(Channel::angular_velocity, "rad/s", 1.5), 1.5);
  EXPECT_DOUBLE_EQ(si(Channel::angular_frequency, "Hz", 1.0), 2 * std::numbers::pi);
  EXPECT_DOUBLE_EQ(si(Channel::deflection_angle, "[mrad]", 5.0), 5e-3);
  EXPECT_DOUBLE_EQ(si(Channel::deflection_angle, "°", 180.0), std::numbers::pi);
  EXPECT_DOUBLE_EQ(si(Channel::deflection_angle, "deg", 90.0), std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(si(Channel::time, "[min]", 2.0), 120.0);
  EXPECT_DOUBLE_EQ(si(Channel::time, "ms", 2.0), 2e-3);
  EXPECT_DOUBLE_EQ(si(Channel::strain, "[%]", 12.0), 0.12);
  EXPECT_DOUBLE_EQ(si(Channel::strain, "[1]", 0.12), 0.12);
  EXPECT_DOUBLE_EQ(si(Channel::temperature, "°C", 25.0), 298.15);
  EXPECT_DOUBLE_EQ(si(Channel::temperature,
                      "[\xC2\xB0"
                      "C]",
                      25.0),
                   298.15);
  EXPECT_DOUBLE_EQ(si(Channel::gap, "[µm]", 1000.0), 1e-3);
  EXPECT_DOUBLE_EQ(si(Channel::gap, "mm", 1.0), 1e-3);
  EXPECT_DOUBLE_EQ(si(Channel::shear_rate, "s-¹", 4.0), 4.0);
  EXPECT_DOUBLE_EQ(si(Channel::normal_force, "mN", 4.0), 4e-3);
}

TEST(Units, UnknownOrMisfitUnitsAreRefused) {
  EXPECT_FALSE(acquisition::parse_unit("furlong"));
  EXPECT_FALSE(acquisition::unit_for_channel(Channel::torque, "mm"));
  EXPECT_FALSE(acquisition::unit_for_channel(Channel::gap, "N"));
  EXPECT_FALSE(acquisition::unit_for_channel(Channel::time, ""));
  // Case matters: mPa is not MPa.
  EXPECT_DOUBLE_EQ(si(Channel::shear_stress, "MPa", 1.0), 1e6);
  EXPECT_DOUBLE_EQ(si(Channel::shear_stress, "mPa", 1.0), 1e-3);
}

TEST(Channels, LabelsInEveryLanguage) {
  const std::pair<const char*, Channel> cases[] = {
      {"Torque", Channel::torque},
      {"Couple", Channel::torque},
      {"Drehmoment", Channel::torque},
      {"Normal Force", Channel::normal_force},
      {"Force Normale", Channel::normal_force},
      {"Normalkraft", Channel::normal_force},
      {"Força Normal", Channel::normal_force},
      {"Gap", Channel::gap},
      {"Entrefer", Channel::gap},
      {"Spalt", Channel::gap},
      {"Rotational Speed", Channel::rotation_speed},
      {"Speed", Channel::rotation_speed},
      {"Vitesse de rotation", Channel::rotation_speed},
      {"Deflection Angle", Channel::deflection_angle},
      {"Angle de déflexion", Channel::deflection_angle},
      {"Angular displacement", Channel::deflection_angle},
      {"Time", Channel::time},
      {"Temps", Channel::time},
      {"Zeit", Channel::time},
      {"Tempo", Channel::time},
      {"Time (sequence)", Channel::time},
      {"Time (action)", Channel::step_time},
      {"Status", Channel::status},
      {"Etat", Channel::status},
      {"État", Channel::status},
      {"Point No.", Channel::point_number},
      {"Meas. Pts.", Channel::point_number},
      {"  SHEAR   rate ", Channel::shear_rate},
      {"Storage Modulus", Channel::other},
  };
  for (const auto& [label, channel] : cases) {
    EXPECT_EQ(acquisition::channel_from_label(label), channel) << label;
  }
  EXPECT_EQ(acquisition::channel_from_name("normal_force"), Channel::normal_force);
  EXPECT_EQ(acquisition::to_string(Channel::deflection_angle), "deflection_angle");
}

TEST(Numbers, DecimalCommaFromUnambiguousValues) {
  acquisition::DecimalDetector detector;
  for (int i = 0; i < 30; ++i) detector.observe("2,3981");
  EXPECT_EQ(detector.decision(false), ',');
  acquisition::DecimalDetector exponent;
  exponent.observe("1,284E-003");  // three digits, but before an exponent: decimal
  EXPECT_EQ(exponent.decision(true), ',');
}

TEST(Numbers, ThousandsAreNotDecimals) {
  acquisition::DecimalDetector detector;
  detector.observe("1,460");  // ambiguous alone: casts no vote
  EXPECT_FALSE(detector.decision(false).has_value());
  detector.observe("1,513.682");
  detector.observe("0.000993");
  EXPECT_EQ(detector.decision(true), '.');

  using acquisition::parse_number;
  EXPECT_DOUBLE_EQ(parse_number("1,460", '.').value, 1460.0);
  EXPECT_TRUE(parse_number("1,460", '.').grouped);
  EXPECT_DOUBLE_EQ(parse_number("1,513.682", '.').value, 1513.682);
  EXPECT_DOUBLE_EQ(parse_number("12,345,678", '.').value, 12345678.0);
  EXPECT_DOUBLE_EQ(parse_number("2,21E+04", ',').value, 2.21e4);
  EXPECT_DOUBLE_EQ(parse_number("-8.3392E-05", '.').value, -8.3392e-5);
  EXPECT_DOUBLE_EQ(parse_number("+4", '.').value, 4.0);
  EXPECT_DOUBLE_EQ(parse_number("1.234,5", ',').value, 1234.5);
  EXPECT_EQ(parse_number("2,3981", '.').kind, acquisition::NumberParse::invalid);  // bad group
  EXPECT_EQ(parse_number("1,2,3", '.').kind, acquisition::NumberParse::invalid);
  EXPECT_EQ(parse_number("abc", '.').kind, acquisition::NumberParse::invalid);
  EXPECT_EQ(parse_number("1e", '.').kind, acquisition::NumberParse::invalid);
  EXPECT_EQ(parse_number("", '.').kind, acquisition::NumberParse::missing);
  EXPECT_EQ(parse_number(" NaN ", '.').kind, acquisition::NumberParse::missing);
}
