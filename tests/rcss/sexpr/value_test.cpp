#include "rcss/sexpr/value.hpp"

#include <gtest/gtest.h>

namespace hamr::rcss::sexpr {
namespace {

TEST(ValueTest, ReadsNumbersInRcssForms) {
  EXPECT_EQ(parse_real("100"), 100.0);
  EXPECT_EQ(parse_real("-0.5"), -0.5);
  EXPECT_EQ(parse_real(".5"), 0.5);
  EXPECT_EQ(parse_real("+3"), 3.0);
  EXPECT_EQ(parse_real("1e2"), 100.0);
  EXPECT_EQ(parse_real("1.5E-3"), 0.0015);
  EXPECT_EQ(parse_real("4.04541e-05"), 4.04541e-05);
}

TEST(ValueTest, RejectsWhatTheScannerRejects) {
  EXPECT_FALSE(parse_real("100."));
  EXPECT_FALSE(parse_real("1e"));
  EXPECT_FALSE(parse_real("abc"));
  EXPECT_FALSE(parse_real("inf"));
  EXPECT_FALSE(parse_real("nan"));
  EXPECT_FALSE(parse_real(""));
  EXPECT_FALSE(parse_real("-"));
  EXPECT_FALSE(parse_real("1e999"));
}

TEST(ValueTest, ReadsIntegers) {
  EXPECT_EQ(parse_integer("42"), 42);
  EXPECT_EQ(parse_integer("-7"), -7);
  EXPECT_EQ(parse_integer("+7"), 7);
  EXPECT_FALSE(parse_integer("4.2"));
  EXPECT_FALSE(parse_integer("99999999999999999999999"));
  EXPECT_FALSE(parse_integer("+"));
}

TEST(ValueTest, StringsAreNotNumbers) {
  EXPECT_FALSE(Value::string("12").as_double());
  EXPECT_EQ(Value::symbol("12").as_int(), 12);
}

TEST(ValueTest, HeadIsTheLeadingSymbol) {
  EXPECT_EQ(Value::list({Value::symbol("dash"), Value::symbol("1")}).head(), "dash");
  EXPECT_EQ(Value::list({Value::string("dash")}).head(), "");
  EXPECT_EQ(Value::list().head(), "");
  EXPECT_EQ(Value::symbol("x").head(), "");
}

}  // namespace
}  // namespace hamr::rcss::sexpr
