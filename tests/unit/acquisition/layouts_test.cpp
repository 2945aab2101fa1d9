// The annular log rewritten in memory in other layouts (rSpace with ';' and decimal comma, French,
// German and Portuguese RheoCompass, torque in µN·m, TRIOS, a mapped CSV) must give the same SI
// values as the original, to 1e-12 relative.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "meniscus/acquisition/parse.hpp"
#include "test_support.hpp"

namespace acquisition = meniscus::acquisition;
using acquisition::Channel;
using namespace acquisition_test;

namespace {

constexpr Channel compared[] = {Channel::time, Channel::torque,         Channel::normal_force,
                                Channel::gap,  Channel::rotation_speed, Channel::deflection_angle};

const acquisition::Export& original() {
  static const acquisition::Export parsed =
      acquisition::parse_export(read_data("annular-ps500-eps0.03.csv"), "annular.csv");
  return parsed;
}

void expect_same_si_values(const acquisition::Export& other) {
  const auto& reference = original();
  EXPECT_FALSE(other.has_errors());
  ASSERT_EQ(other.blocks.size(), reference.blocks.size());
  for (std::size_t b = 0; b < reference.blocks.size(); ++b) {
    const auto& ref = reference.blocks[b];
    const auto& got = other.blocks[b];
    ASSERT_EQ(got.points.size(), ref.points.size()) << "block " << b;
    for (Channel channel : compared) {
      // TRIOS and rSpace may call the rotation rate an angular velocity: the same quantity.
      const Channel other_name = channel == Channel::rotation_speed && !got.has(channel)
                                     ? Channel::angular_velocity
                                     : channel;
      ASSERT_TRUE(got.has(other_name)) << acquisition::to_string(channel);
      const std::vector<double> expected = ref.values(channel);
      const std::vector<double> actual = got.values(other_name);
      for (std::size_t i = 0; i < expected.size(); ++i) {
        const double tolerance = 1e-12 * std::abs(expected[i]);
        ASSERT_NEAR(actual[i], expected[i], tolerance)
            << acquisition::to_string(channel) << " block " << b << " point " << i;
      }
    }
  }
}

// The annular log written as RheoCompass text in `language`, in UTF-16 as the instrument writes.
acquisition::Export parse_rheocompass_in(const RheoCompassLanguage& language,
                                         const std::string& name) {
  return acquisition::parse_export(utf8_to_utf16le(write_rheocompass(read_annular_log(), language)),
                                   name);
}

}  // namespace

TEST(Layouts, RSpaceSemicolonDecimalComma) {
  const auto parsed =
      acquisition::parse_export(write_rspace(read_annular_log(), ';', ',', false), "rspace.csv");
  EXPECT_EQ(parsed.format, acquisition::Format::rspace);
  EXPECT_EQ(parsed.field_separator, ';');
  EXPECT_EQ(parsed.number_style.decimal, ',');
  expect_same_si_values(parsed);
  EXPECT_EQ(parsed.blocks[2].name, "Step 3");
}

TEST(Layouts, RSpaceCommaDecimalPointWithBom) {
  const auto parsed = acquisition::parse_export(
      "\xEF\xBB\xBF" + write_rspace(read_annular_log(), ',', '.', false), "rspace.csv");
  EXPECT_EQ(parsed.encoding, acquisition::Encoding::utf8_bom);
  EXPECT_EQ(parsed.number_style.decimal, '.');
  expect_same_si_values(parsed);
}

TEST(Layouts, RSpaceStepsToldApartByTheActionClockRestarting) {
  const auto parsed =
      acquisition::parse_export(write_rspace(read_annular_log(), ';', ',', true), "rspace.csv");
  expect_same_si_values(parsed);
  EXPECT_EQ(parsed.blocks[0].name, "Shear rate table");
  EXPECT_EQ(parsed.blocks[1].name, "Shear rate table (2)");
}

TEST(Layouts, FrenchRheoCompass) {
  const auto parsed = parse_rheocompass_in(french_rheocompass(), "annulaire.csv");
  EXPECT_EQ(parsed.language, "fr");
  EXPECT_EQ(parsed.number_style.decimal, ',');
  expect_same_si_values(parsed);
  EXPECT_EQ(parsed.blocks[0].invalid_points, 3u);
  EXPECT_EQ(parsed.blocks[0].points[50].quality, "invalide");
}

TEST(Layouts, GermanRheoCompass) {
  const auto parsed = parse_rheocompass_in(german_rheocompass(), "ringscher.csv");
  EXPECT_EQ(parsed.language, "de");
  expect_same_si_values(parsed);
  EXPECT_EQ(parsed.blocks[0].invalid_points, 3u);
}

TEST(Layouts, PortugueseRheoCompass) {
  const auto parsed = parse_rheocompass_in(portuguese_rheocompass(), "anular.csv");
  EXPECT_EQ(parsed.language, "pt");
  expect_same_si_values(parsed);
}

TEST(Layouts, TorqueInMicroNewtonMetres) {
  const AnnularLog log = with_torque_in_micro_newton_metres(read_annular_log());
  const auto parsed = acquisition::parse_export(
      utf8_to_utf16le(write_rheocompass(log, RheoCompassLanguage{})), "annular-uNm.csv");
  EXPECT_EQ(parsed.blocks[0].columns[*parsed.blocks[0].find(Channel::torque)].unit,
            "\xC2\xB5N\xC2\xB7m");
  expect_same_si_values(parsed);
}

TEST(Layouts, TriosText) {
  const AnnularLog log = read_annular_log();
  std::string out =
      "Filename\tC:\\TA\\annular.tri\nInstrument name\tDHR-3\nOperator\tLab\n"
      "rundate\t3/12/2026\nGeometry name\tannular cell\n"
      "[Geometry Parameters]\nGap\t9800 µm\n";
  for (std::size_t k = 0; k < log.intervals.size(); ++k) {
    out += "[step]\nFlow peak hold - " + std::to_string(k + 1) + "\n";
    out += "Number of points\t" + std::to_string(log.intervals[k].rows.size()) + "\n";
    out += "Step time\tTime\tTorque\tAxial force\tGap\tVelocity\tDisplacement\n";
    out += "s\tmin\tµN.m\tN\tµm\trad/s\trad\n";
    for (const auto& cells : log.intervals[k].rows) {
      const std::vector<std::string> row = {
          "0",
          scaled(cells[cell::time], 1.0 / 60),
          scaled(cells[cell::torque], 1e3),
          cells[cell::force],
          scaled(cells[cell::gap], 1e3),
          scaled(cells[cell::speed], 2 * 3.14159265358979323846 / 60),
          cells[cell::angle]};
      out += join(row, '\t') + "\n";
    }
    out += "\n";
  }
  const auto parsed = acquisition::parse_export(out, "annular-trios.txt");
  EXPECT_EQ(parsed.format, acquisition::Format::trios);
  EXPECT_EQ(parsed.metadata_value("Operator"), "Lab");
  ASSERT_TRUE(parsed.blocks[0].header_gap_m.has_value());
  EXPECT_DOUBLE_EQ(*parsed.blocks[0].header_gap_m, 9.8e-3);
  EXPECT_EQ(parsed.blocks[0].name, "Flow peak hold - 1");
  expect_same_si_values(parsed);
}

TEST(Layouts, MappedCsv) {
  const AnnularLog log = read_annular_log();
  std::string out = "# lab logger\nstep|t|M|F|h|n|phi\n";
  for (std::size_t k = 0; k < log.intervals.size(); ++k) {
    for (const auto& cells : log.intervals[k].rows) {
      out += join({std::to_string(k + 1), cells[cell::time], cells[cell::torque],
                   cells[cell::force], cells[cell::gap], cells[cell::speed], cells[cell::angle]},
                  '|') +
             "\n";
    }
  }
  const auto mapping = acquisition::parse_column_mapping(
      "separator = pipe\nheader_line = 2\nblock_column = step\n"
      "time = t [s]\ntorque = M [mN·m]\nnormal_force = #4 [N]\ngap = h [mm]\n"
      "rotation_speed = n [1/min]\ndeflection_angle = phi [rad]  # plate angle\n",
      "mapping.txt");
  acquisition::ParseOptions options;
  options.mapping = mapping;
  const auto parsed = acquisition::parse_export(out, "logger.csv", options);
  EXPECT_EQ(parsed.format, acquisition::Format::generic_csv);
  expect_same_si_values(parsed);
  EXPECT_EQ(parsed.blocks[3].name, "4");
}

TEST(Layouts, UnknownLabelsReadFromTheirUnits) {
  // A Spanish template: "Par" and "Fuerza normal" are not in the label tables, their units are.
  const std::string text =
      "Action Name;Tiempo(s);Time (action)(s);Par(mN m);Fuerza normal(N);Gap(mm);"
      "Angular displacement(rad)\n"
      "Paso 1;0,5;0,5;4,2;2,95;9,7;0,026\nPaso 1;1,0;1,0;8,0;2,96;9,7;0,052\n";
  const auto parsed = acquisition::parse_export(text, "es.csv");
  const auto& block = parsed.blocks[0];
  ASSERT_TRUE(block.has(Channel::torque));
  EXPECT_EQ(block.columns[*block.find(Channel::torque)].label, "Par");
  EXPECT_DOUBLE_EQ(block.points[1].values[*block.find(Channel::torque)], 8e-3);
  ASSERT_TRUE(block.has(Channel::normal_force));
  EXPECT_FALSE(parsed.has_errors());
  ASSERT_FALSE(parsed.issues.empty());
  EXPECT_NE(parsed.issues[0].message.find("read as torque from its unit"), std::string::npos);
}
