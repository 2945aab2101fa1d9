// Every real export in tests/data/rheometer is read: blocks, columns, units and point counts must
// equal what a naive, independent scan of the file finds.
#include <gtest/gtest.h>

#include <cmath>

#include "meniscus/acquisition/annular_channels.hpp"
#include "meniscus/acquisition/parse.hpp"
#include "test_support.hpp"

namespace acquisition = meniscus::acquisition;
using acquisition::Channel;
using namespace acquisition_test;

namespace {

// A real export as read from tests/data/rheometer, and as parsed.
struct RealFile {
  std::string bytes;
  acquisition::Export parsed;
};
RealFile read_real_file(const std::string& name) {
  std::string bytes = read_data(name);
  acquisition::Export parsed = acquisition::parse_export(bytes, name);
  return {std::move(bytes), std::move(parsed)};
}

void expect_matches_scan(const acquisition::Export& parsed,
                         const std::vector<ScannedBlock>& scanned) {
  ASSERT_EQ(parsed.blocks.size(), scanned.size());
  for (std::size_t b = 0; b < scanned.size(); ++b) {
    SCOPED_TRACE("block " + std::to_string(b));
    const auto& block = parsed.blocks[b];
    EXPECT_EQ(block.line, scanned[b].start_line);
    ASSERT_EQ(block.columns.size(), scanned[b].labels.size());
    for (std::size_t c = 0; c < block.columns.size(); ++c) {
      EXPECT_EQ(block.columns[c].label, scanned[b].labels[c]);
      EXPECT_EQ(block.columns[c].unit, scanned[b].units[c]);
    }
    EXPECT_EQ(block.points.size(), scanned[b].data_rows);
    EXPECT_EQ(block.rows, scanned[b].data_rows);
    EXPECT_EQ(block.skipped_rows, 0u);
    ASSERT_TRUE(block.declared_points.has_value());
    EXPECT_EQ(*block.declared_points, scanned[b].data_rows);
  }
  EXPECT_FALSE(parsed.has_errors());
}

}  // namespace

TEST(RealFiles, RheoCompassViscosityCurve) {
  const auto [bytes, parsed] = read_real_file("antonpaar_rheocompass_en_viscosity-curve_utf16.csv");
  EXPECT_EQ(parsed.format, acquisition::Format::rheocompass);
  EXPECT_EQ(parsed.encoding, acquisition::Encoding::utf16le);
  EXPECT_EQ(parsed.language, "en");
  EXPECT_EQ(parsed.number_style.decimal, '.');
  expect_matches_scan(parsed, scan_rheocompass(utf16le_to_utf8(bytes)));
  EXPECT_EQ(parsed.blocks.size(), 11u);
  EXPECT_EQ(parsed.point_count(), 11u * 25u);

  const auto& first = parsed.blocks.front();
  EXPECT_EQ(first.test, "Steady State Viscosity Curve-LO80C");
  EXPECT_EQ(first.result, "Viscosity curve 1");
  EXPECT_EQ(first.interval, 1);
  EXPECT_TRUE(first.has(Channel::shear_rate));
  EXPECT_TRUE(first.has(Channel::viscosity));
  // The second header row qualifies the time column.
  EXPECT_EQ(first.columns[*first.find(Channel::time)].sublabel, "Constant component");
  // Row 3 of the first block: "3  30.000  0.0215  -8.3392E-05  -3.9  -0.002733  Dy_auto".
  const auto& point = first.points[2];
  EXPECT_EQ(point.line, 13u);
  EXPECT_EQ(point.number, 3);
  EXPECT_EQ(point.status, "Dy_auto");
  EXPECT_DOUBLE_EQ(point.values[*first.find(Channel::time)], 30.0);
  EXPECT_DOUBLE_EQ(point.values[*first.find(Channel::shear_stress)], -8.3392E-05);
  EXPECT_DOUBLE_EQ(point.values[*first.find(Channel::viscosity)], -3.9e-3);    // mPa·s
  EXPECT_DOUBLE_EQ(point.values[*first.find(Channel::torque)], -0.002733e-6);  // µN·m
  EXPECT_EQ(first.columns[*first.find(Channel::torque)].si_unit, "N m");
}

TEST(RealFiles, RheoCompassStressRelaxation) {
  const auto [bytes, parsed] =
      read_real_file("antonpaar_rheocompass_en_stress-relaxation_utf16.csv");
  EXPECT_EQ(parsed.format, acquisition::Format::rheocompass);
  expect_matches_scan(parsed, scan_rheocompass(utf16le_to_utf8(bytes)));
  ASSERT_EQ(parsed.blocks.size(), 1u);
  const auto& block = parsed.blocks[0];
  EXPECT_EQ(block.points.size(), 451u);
  // Strain is written in %: 2.96 % is 0.0296.
  EXPECT_DOUBLE_EQ(block.points[0].values[*block.find(Channel::strain)], 0.0296);
  EXPECT_DOUBLE_EQ(block.points[0].values[*block.find(Channel::torque)], 0.011214e-3);
  EXPECT_EQ(parsed.metadata_value("Project"), "Relaxation Test | DESKTOP-4HEH0CM, 8/20/2019 | 3");
}

TEST(RealFiles, RheoplusAmplitudeSweep) {
  const auto [bytes, parsed] = read_real_file("antonpaar_rheoplus_mcr302_amplitude-sweep.txt");
  EXPECT_EQ(parsed.format, acquisition::Format::rheoplus);
  EXPECT_EQ(parsed.encoding, acquisition::Encoding::utf8);
  EXPECT_EQ(parsed.number_style.decimal, '.');
  EXPECT_EQ(parsed.number_style.thousands, ',');
  expect_matches_scan(parsed, scan_rheoplus(bytes));
  ASSERT_EQ(parsed.blocks.size(), 5u);

  const auto& first = parsed.blocks[0];
  EXPECT_EQ(first.test, "sw_02_06_21_s1_set2_coatedpellet_1 1");
  ASSERT_TRUE(first.header_gap_m.has_value());
  EXPECT_DOUBLE_EQ(*first.header_gap_m, 1.5e-3);
  // Point 8: torque "1,460" µNm is 1460 µN·m, not 1.46.
  const auto& point = first.points[7];
  EXPECT_EQ(point.number, 8);
  EXPECT_DOUBLE_EQ(point.values[*first.find(Channel::torque)], 1460e-6);
  EXPECT_DOUBLE_EQ(point.values[*first.find(Channel::deflection_angle)], 0.0503e-3);  // mrad
  EXPECT_DOUBLE_EQ(point.values[*first.find(Channel::strain)], 0.025e-2);             // %
  // "Pa∑s" (mojibake of Pa·s) is read as Pa·s.
  const auto complex_viscosity =
      std::find_if(first.columns.begin(), first.columns.end(),
                   [](const auto& c) { return c.label == "Complex Viscosity"; });
  ASSERT_NE(complex_viscosity, first.columns.end());
  EXPECT_EQ(complex_viscosity->si_unit, "Pa s");
  EXPECT_EQ(parsed.metadata_value("Device"), "MCR302 SN81338429; FW3.71; Slot(7,-1)");

  // No time, gap or speed column: the report says so, and where the header gives the gap.
  const auto report = acquisition::required_annular_channels(parsed);
  ASSERT_EQ(report.blocks.size(), 5u);
  EXPECT_FALSE(report.usable());
  const auto& channels = report.blocks[0];
  EXPECT_EQ(channels.find(Channel::time)->availability, acquisition::Availability::missing);
  EXPECT_EQ(channels.find(Channel::gap)->availability, acquisition::Availability::derivable);
  EXPECT_EQ(channels.find(Channel::torque)->availability, acquisition::Availability::present);
}

TEST(RealFiles, DetectFormat) {
  EXPECT_EQ(
      acquisition::detect_format(read_data("antonpaar_rheocompass_en_viscosity-curve_utf16.csv")),
      acquisition::Format::rheocompass);
  EXPECT_EQ(acquisition::detect_format(read_data("annular-ps500-eps0.03.csv")),
            acquisition::Format::rheocompass);
  EXPECT_EQ(acquisition::detect_format(read_data("antonpaar_rheoplus_mcr302_amplitude-sweep.txt")),
            acquisition::Format::rheoplus);
  EXPECT_EQ(acquisition::detect_format("just some text\nwithout structure\n"),
            acquisition::Format::auto_detect);
}
