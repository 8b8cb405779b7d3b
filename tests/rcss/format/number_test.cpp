#include "rcss/format/number.hpp"

#include <cmath>
#include <cstdio>
#include <random>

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

// The fast path for short decimals must print exactly what printf's %g
// prints, for the quantised values sensors emit and for arbitrary doubles.
TEST(NumberTest, AgreesWithPrintfG) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> wide(-200.0, 200.0);
  std::uniform_int_distribution<int> decimals(0, 6);
  for (int i = 0; i < 200000; ++i) {
    double value = wide(rng);
    if (i % 2 == 0) {
      const double scale = std::pow(10.0, decimals(rng));
      value = std::round(value * scale) / scale;
    }
    if (i % 7 == 0) {
      value *= 1e-5;
    }
    char expected[64];
    std::snprintf(expected, sizeof expected, "%g", value);
    ASSERT_EQ(number(value), expected) << "value " << value;
  }
  EXPECT_EQ(number(123456.7), "123457");
  EXPECT_EQ(number(999999.5), "1e+06");
  EXPECT_EQ(number(0.0001), "0.0001");
  EXPECT_EQ(number(0.00001), "1e-05");
}

TEST(NumberTest, RoundsToSteps) {
  EXPECT_DOUBLE_EQ(round_to(70.84, 0.1), 70.8);
  EXPECT_DOUBLE_EQ(round_to(0.25, 0.1), 0.3);
  EXPECT_DOUBLE_EQ(round_to(-0.25, 0.1), -0.3);
}

}  // namespace
}  // namespace hamr::rcss::format
