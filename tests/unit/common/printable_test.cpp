// User text in messages and logs: control characters and bytes that are not UTF-8 become \xNN;
// printable text, UTF-8 letters included, stays as it is.
#include "meniscus/common/printable.hpp"

#include <gtest/gtest.h>

#include <string>

namespace meniscus {
namespace {

TEST(Printable, PrintableTextAndUtf8StayAsTheyAre) {
  EXPECT_EQ(printable("grains.diameter_m"), "grains.diameter_m");
  EXPECT_EQ(printable("Ã©tude \xce\xbc=0.1 \xe2\x82\xac \xf0\x9f\x99\x82"),
            "Ã©tude \xce\xbc=0.1 \xe2\x82\xac \xf0\x9f\x99\x82");
}

TEST(Printable, ControlCharactersBecomeHexEscapes) {
  EXPECT_EQ(printable("id\n2024-01-01 [info] forged"), "id\\x0a2024-01-01 [info] forged");
  EXPECT_EQ(printable("\x1b[2J\x1b[31mred"), "\\x1b[2J\\x1b[31mred");
  EXPECT_EQ(printable(std::string("a\0b\x7f", 4)), "a\\x00b\\x7f");
}

TEST(Printable, BytesThatAreNotUtf8BecomeHexEscapes) {
  EXPECT_EQ(printable("\xff\xfe"), "\\xff\\xfe");
  EXPECT_EQ(printable("\xc3"), "\\xc3");                             // cut short
  EXPECT_EQ(printable("\xc0\xaf"), "\\xc0\\xaf");                    // overlong '/'
  EXPECT_EQ(printable("\xed\xa0\x80"), "\\xed\\xa0\\x80");           // a UTF-16 surrogate
  EXPECT_EQ(printable("\xf4\x90\x80\x80"), "\\xf4\\x90\\x80\\x80");  // above U+10FFFF
}

}  // namespace
}  // namespace meniscus
