// Format details not covered by the sample files: explicit formats, TRIOS variants, mapping
// errors, headers without units.
#include <gtest/gtest.h>

#include <sstream>

#include "meniscus/acquisition/parse.hpp"
#include "test_support.hpp"

namespace acquisition = meniscus::acquisition;
using acquisition::Channel;
using acquisition::Format;
using acquisition::ParseError;
using namespace acquisition_test;

namespace {

std::string message_of(const std::string& bytes, acquisition::ParseOptions options = {}) {
  try {
    acquisition::parse_export(bytes, "f.txt", options);
  } catch (const ParseError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(Formats, ParsesFromAStream) {
  std::istringstream in(read_data("antonpaar_rheoplus_mcr302_amplitude-sweep.txt"));
  const auto parsed = acquisition::parse_export(in, "stream.txt");
  EXPECT_EQ(parsed.format, Format::rheoplus);
  EXPECT_EQ(parsed.point_count(), 65u);
}

TEST(Formats, NamesAndDetection) {
  EXPECT_EQ(acquisition::format_from_name("auto"), Format::auto_detect);
  EXPECT_EQ(acquisition::format_from_name("RheoCompass"), Format::rheocompass);
  EXPECT_EQ(acquisition::format_from_name("csv"), Format::generic_csv);
  EXPECT_FALSE(acquisition::format_from_name("xlsx"));
  EXPECT_EQ(acquisition::detect_format("Action Name;Torque(N m)\n"), Format::rspace);
  EXPECT_EQ(acquisition::detect_format("Filename\tx.tri\n[step]\n"), Format::trios);
}

TEST(Formats, WrongExplicitFormatIsAClearError) {
  acquisition::ParseOptions options;
  options.format = Format::rspace;
  const std::string message =
      message_of(utf16le_to_utf8(read_data("annular-ps500-eps0.03.csv")), options);
  EXPECT_NE(message.find("no rSpace header row"), std::string::npos) << message;
  options.format = Format::generic_csv;
  EXPECT_NE(message_of("a,b\n1,2\n", options).find("needs a column mapping"), std::string::npos);
}

TEST(Formats, RheoCompassWithoutUnitsRow) {
  const std::string text =
      "Project:\tp\r\n\r\nTest:\tt\r\n\r\nResult:\tr\r\n\r\nInterval and data points:\t1\t2\r\n"
      "Interval data:\tPoint No.\tTime\tTorque\r\n\t1\t0.5\t3.2\r\n\t2\t1.0\t3.3\r\n";
  const std::string message = message_of(text);
  EXPECT_NE(message.find("f.txt:9: no units row after the column header at line 8"),
            std::string::npos)
      << message;
}

TEST(Formats, MeasuredChannelWithoutUnit) {
  const std::string text =
      "Project:\tp\r\n\r\nInterval and data points:\t1\t1\r\n"
      "Interval data:\tPoint No.\tTime\tTorque\r\n\t\t\t\r\n\t\t[s]\t\r\n\t1\t0.5\t3.2\r\n";
  const std::string message = message_of(text);
  EXPECT_NE(message.find("f.txt:6:4: no unit for 'Torque'"), std::string::npos) << message;
}

TEST(Formats, TriosCommaSeparatedWithSectionsAndStatus) {
  const std::string text =
      "Filename,run.tri\nOperator,Ana\n[Geometry Parameters]\nGap 1000 µm\n[step]\n"
      "Flow sweep - 1\nStress,Shear rate,Viscosity,Step time,Temperature,Torque\n"
      "Pa,1/s,Pa.s,min,°C,µN.m\n1.5,10,0.15,0.5,25,120\n2.5,20,0.125,1.0,25.1,200\n\n"
      "[step]\nFlow sweep - 2\nStress,Torque\nPa,µN.m\n3,240\n";
  const auto parsed = acquisition::parse_export(text, "trios.csv");
  EXPECT_EQ(parsed.format, Format::trios);
  EXPECT_EQ(parsed.field_separator, ',');
  ASSERT_EQ(parsed.blocks.size(), 2u);
  const auto& first = parsed.blocks[0];
  EXPECT_EQ(first.name, "Flow sweep - 1");
  EXPECT_EQ(first.line, 5u);
  ASSERT_TRUE(first.header_gap_m);
  EXPECT_DOUBLE_EQ(*first.header_gap_m, 1e-3);
  EXPECT_DOUBLE_EQ(first.points[1].values[*first.find(Channel::step_time)], 60.0);
  EXPECT_DOUBLE_EQ(first.points[1].values[*first.find(Channel::temperature)], 298.25);
  EXPECT_DOUBLE_EQ(first.points[1].values[*first.find(Channel::torque)], 200e-6);
  EXPECT_DOUBLE_EQ(first.points[1].values[*first.find(Channel::viscosity)], 0.125);
  EXPECT_EQ(parsed.blocks[1].points.size(), 1u);
  EXPECT_EQ(parsed.metadata_value("Geometry Parameters: Gap"), "1000 µm");
}

TEST(Formats, ColumnMappingErrorsNameTheLine) {
  const auto error_of = [](const std::string& text) {
    try {
      acquisition::parse_column_mapping(text, "map.txt");
    } catch (const ParseError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_of("torque = M [mN m]\nflux = F\n").rfind("map.txt:2: unknown key 'flux'", 0),
            0u);
  EXPECT_NE(error_of("decimal = semicolon\n").find("map.txt:1"), std::string::npos);
  EXPECT_NE(error_of("gap = #0 [mm]\n").find("#1, #2"), std::string::npos);
  EXPECT_NE(error_of("just words\n").find("key = value"), std::string::npos);

  acquisition::ParseOptions options;
  options.mapping = acquisition::parse_column_mapping("torque = Moment [mN m]\n", "map.txt");
  const std::string message = message_of("t;M\n1;2\n", options);
  EXPECT_NE(message.find("f.txt:1: the column mapping puts torque in column 'Moment'"),
            std::string::npos)
      << message;
}

TEST(Formats, MappedColumnWithoutAnyUnitIsRefused) {
  acquisition::ParseOptions options;
  options.mapping = acquisition::parse_column_mapping("torque = M\n", "map.txt");
  const std::string message = message_of("t [s];M\n1;2\n", options);
  EXPECT_NE(message.find("no unit for 'M'"), std::string::npos) << message;
  // With a units row instead, it reads.
  options.mapping = acquisition::parse_column_mapping("torque = M\nunits_line = 2\n", "map.txt");
  const auto parsed = acquisition::parse_export("t;M\ns;mN.m\n1;2,5\n", "u.csv", options);
  EXPECT_DOUBLE_EQ(parsed.blocks[0].points[0].values[1], 2.5e-3);
  // "t" names no channel; its unit is converted all the same.
  EXPECT_DOUBLE_EQ(parsed.blocks[0].points[0].values[0], 1.0);
}
