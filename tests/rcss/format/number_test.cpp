#include "rcss/format/number.hpp"

#include <gtest/gtest.h>

namespace hamr::rcss::format {
namespace {

std::string number(double value) {
  std::string out;
  append_number(out, value);
  return out;
}

TEST(NumberTest, PrintsLikeRcssserverOstreams) {
  EXPECT_EQ(number(125.09596), "125.096");
  EXPECT_EQ(number(0.006435331), "0.00643533");
  EXPECT_EQ(number(4.045412e-05), "4.04541e-05");
  EXPECT_EQ(number(-0.0), "-0");
  EXPECT_EQ(number(100.0), "100");
  EXPECT_EQ(number(130600.0), "130600");
  EXPECT_EQ(number(0.7), "0.7");
}

TEST(NumberTest, RoundsToSteps) {
  EXPECT_DOUBLE_EQ(round_to(70.84, 0.1), 70.8);
  EXPECT_DOUBLE_EQ(round_to(0.25, 0.1), 0.3);
  EXPECT_DOUBLE_EQ(round_to(-0.25, 0.1), -0.3);
}

}  // namespace
}  // namespace hamr::rcss::format
