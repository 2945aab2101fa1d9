#include "meniscus/acquisition/units.hpp"
#include <gtest/gtest.h>
using namespace meniscus::acquisition;
TEST(Units, Placeholder) {
  EXPECT_TRUE(parse_unit("mN·m"));
}
