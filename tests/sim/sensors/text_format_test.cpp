#include "sim/sensors/text_format.hpp"

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include <gtest/gtest.h>

namespace hamr::sim::sensors {
namespace {

std::string printf_g(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

std::string ours(double value) {
  std::string out;
  append_number(out, value);
  return out;
}

TEST(TextFormatTest, PrintsLikePrintfG) {
  for (double v : {0.0, -0.0, 1.0, -1.0, 70.8, 0.1, 0.05, 62.8, 125.096, 0.00643533, 4.04541e-05,
                   130600.0, 999999.0, 999999.5, 1e6, 1234567.0, 0.0001, 0.00009999, 17.2965,
                   -0.6176, 10.000000000000002, 9.600000000000001, 2.9000000000000004, -12.346,
                   1.0000004, 1.0000006, 0.30000000000000004, 52.5}) {
    EXPECT_EQ(ours(v), printf_g(v)) << v;
  }
}

TEST(TextFormatTest, MatchesPrintfOnRandomAndQuantisedValues) {
  std::mt19937 rng(20261214);
  std::uniform_real_distribution<double> mantissa(-200.0, 200.0);
  std::uniform_int_distribution<int> exponent(-7, 7);
  for (int i = 0; i < 200000; ++i) {
    double v = mantissa(rng) * std::pow(10.0, exponent(rng));
    switch (i % 4) {
      case 1:
        v = quantize(v, 0.1);
        break;
      case 2:
        v = quantize(v, 0.0001);
        break;
      case 3:
        v = quantize(v, 0.01) * 3.0;
        break;
      default:
        break;
    }
    ASSERT_EQ(ours(v), printf_g(v)) << v;
  }
}

TEST(TextFormatTest, QuantizeRoundsHalfToEven) {
  EXPECT_EQ(quantize(0.25, 0.5), 0.0);
  EXPECT_EQ(quantize(0.75, 0.5), 1.0);
  EXPECT_EQ(quantize(2.5, 1.0), 2.0);
  EXPECT_EQ(quantize(1.234, 0.0), 1.234);
}

TEST(TextFormatTest, DegreesTruncateOrRound) {
  EXPECT_EQ(truncated_degrees(rcss::geometry::deg_to_rad(30.0)), 29);
  EXPECT_EQ(rounded_degrees(rcss::geometry::deg_to_rad(30.0)), 30);
  EXPECT_EQ(truncated_degrees(rcss::geometry::deg_to_rad(-45.9)), -45);
  EXPECT_EQ(rounded_degrees(rcss::geometry::deg_to_rad(-45.9)), -46);
}

}  // namespace
}  // namespace hamr::sim::sensors
