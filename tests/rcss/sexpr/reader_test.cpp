#include "rcss/sexpr/reader.hpp"

#include <ostream>
#include <string>

#include <gtest/gtest.h>

#include "rcss/sexpr/writer.hpp"

namespace hamr::rcss::sexpr {
namespace {

std::string round_trip(std::string_view text) {
  auto values = read_all(text);
  EXPECT_TRUE(values.has_value()) << (values ? "" : values.error().message);
  std::string out;
  for (const Value& value : values.value_or(std::vector<Value>{})) {
    write_to(out, value);
  }
  return out;
}

TEST(ReaderTest, ReadsConcatenatedCommands) {
  auto values = read_all("(turn_neck 30)(kick 50 0)(say \"hi there\")");
  ASSERT_TRUE(values);
  ASSERT_EQ(values->size(), 3u);
  EXPECT_EQ((*values)[0].head(), "turn_neck");
  EXPECT_EQ((*values)[1][2].as_int(), 0);
  EXPECT_TRUE((*values)[2][1].is_string());
  EXPECT_EQ((*values)[2][1].text(), "hi there");
}

TEST(ReaderTest, RoundTripsCanonicalMessages) {
  const std::string see =
      "(see 0 ((f c) 10 0 0 0) ((f r t) 70.8 -29) ((b) 1 0 0 0) "
      "((p \"TeamA\" 2) 11 27 0 0 90 90) ((p \"TeamB\" 1 goalie) 14.9 0 0 0 180 180) ((l r) 62.8 90))";
  EXPECT_EQ(round_trip(see), see);
  EXPECT_EQ(round_trip("(init l 1 before_kick_off)"), "(init l 1 before_kick_off)");
}

TEST(ReaderTest, IgnoresTrailingNulsAndWhitespace) {
  const std::string text("  (dash 100)\n\0\0", 15);
  auto values = read_all(text);
  ASSERT_TRUE(values);
  EXPECT_EQ(write((*values)[0]), "(dash 100)");
}

TEST(ReaderTest, KeepsParenthesesInsideStrings) {
  auto value = read_one("(say \"(a) b\")");
  ASSERT_TRUE(value);
  EXPECT_EQ((*value)[1].text(), "(a) b");
}

TEST(ReaderTest, EmptyTextHasNoExpressions) {
  auto values = read_all("");
  ASSERT_TRUE(values);
  EXPECT_TRUE(values->empty());
}

struct MalformedCase {
  const char* text;
  std::size_t offset;
};

void PrintTo(const MalformedCase& c, std::ostream* os) { *os << c.text; }

class ReaderMalformedTest : public ::testing::TestWithParam<MalformedCase> {};

TEST_P(ReaderMalformedTest, FailsWithOffset) {
  auto values = read_all(GetParam().text);
  ASSERT_FALSE(values);
  EXPECT_EQ(values.error().offset, GetParam().offset);
  EXPECT_FALSE(values.error().message.empty());
}

INSTANTIATE_TEST_SUITE_P(Malformed, ReaderMalformedTest,
                         ::testing::Values(MalformedCase{"(dash 100", 0},
                                           MalformedCase{"(dash 100))", 10},
                                           MalformedCase{")", 0},
                                           MalformedCase{"(say \"open)", 5},
                                           MalformedCase{"(a (b (c)) ", 0}));

TEST(ReaderTest, RejectsNulInsideText) {
  const std::string text("(dash\0 100)", 11);
  EXPECT_FALSE(read_all(text));
}

TEST(ReaderTest, BoundsDepth) {
  std::string deep(40, '(');
  deep += std::string(40, ')');
  auto values = read_all(deep);
  ASSERT_FALSE(values);
  EXPECT_NE(values.error().message.find("nested deeper"), std::string::npos);

  ReadLimits generous;
  generous.max_depth = 64;
  EXPECT_TRUE(read_all(deep, generous));
}

TEST(ReaderTest, BoundsSizeAndNodes) {
  const std::string big(9000, 'a');
  EXPECT_FALSE(read_all(big));

  ReadLimits few;
  few.max_nodes = 3;
  EXPECT_TRUE(read_all("(a b)", few));
  EXPECT_FALSE(read_all("(a b c)", few));
}

TEST(ReaderTest, ReadOneWantsExactlyOne) {
  EXPECT_FALSE(read_one("(a)(b)"));
  EXPECT_FALSE(read_one(""));
  EXPECT_TRUE(read_one(" (a) "));
}

}  // namespace
}  // namespace hamr::rcss::sexpr
