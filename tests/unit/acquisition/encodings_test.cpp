// Encodings: UTF-16 with or without a BOM, UTF-8 with a BOM, Windows-1252 exports.
#include <gtest/gtest.h>

#include "meniscus/acquisition/parse.hpp"
#include "test_support.hpp"

namespace acquisition = meniscus::acquisition;
using acquisition::Channel;
using namespace acquisition_test;

TEST(Encodings, Utf16WithoutBom) {
  const std::string bytes = read_data("annular-ps500-eps0.03.csv").substr(2);
  const auto parsed = acquisition::parse_export(bytes, "nobom.csv");
  EXPECT_EQ(parsed.encoding, acquisition::Encoding::utf16le);
  EXPECT_EQ(parsed.point_count(), 1003u);
}

TEST(Encodings, Utf16BigEndian) {
  std::string bytes = read_data("annular-ps500-eps0.03.csv");
  for (std::size_t i = 0; i + 1 < bytes.size(); i += 2) std::swap(bytes[i], bytes[i + 1]);
  const auto parsed = acquisition::parse_export(bytes, "be.csv");
  EXPECT_EQ(parsed.encoding, acquisition::Encoding::utf16be);
  EXPECT_EQ(parsed.point_count(), 1003u);
}

TEST(Encodings, Windows1252Rheoplus) {
  // The Rheoplus file as the old software wrote it: µ as 0xB5 and · as 0xB7.
  std::string bytes = read_data("antonpaar_rheoplus_mcr302_amplitude-sweep.txt");
  bytes = replace_all(bytes, "\xC2\xB5", "\xB5");
  bytes = replace_all(bytes, "Pa\xE2\x88\x91s", "Pa\xB7s");
  const auto parsed = acquisition::parse_export(bytes, "cp1252.txt");
  EXPECT_EQ(parsed.encoding, acquisition::Encoding::windows1252);
  const auto& block = parsed.blocks[0];
  EXPECT_EQ(block.columns[*block.find(Channel::torque)].unit, "\xC2\xB5Nm");
  EXPECT_DOUBLE_EQ(block.points[7].values[*block.find(Channel::torque)], 1460e-6);
  EXPECT_EQ(parsed.point_count(), 5u * 13u);
}
