#include "rcss/sexpr/document.hpp"

#include <string>

#include <gtest/gtest.h>

#include "rcss/sexpr/reader.hpp"
#include "rcss/sexpr/writer.hpp"

namespace hamr::rcss::sexpr {
namespace {

TEST(DocumentTest, ViewsAtomsAndListsInPlace) {
  const std::string text = "(see 12 ((f r t) 70.8 -29) ((p \"Team A\" 3 goalie) 11 27) ((b) 1.5 0))";
  Document document;
  auto see = document.read_one(text);
  ASSERT_TRUE(see) << see.error().message;
  EXPECT_TRUE(see->is_list());
  EXPECT_EQ(see->head(), "see");
  ASSERT_EQ(see->size(), 5u);
  EXPECT_EQ((*see)[1].as_int(), 12);
  const Node flag = (*see)[2];
  ASSERT_EQ(flag.size(), 3u);
  EXPECT_EQ(flag[0].size(), 3u);
  EXPECT_EQ(flag[0][2].text(), "t");
  EXPECT_EQ(flag[1].as_double(), 70.8);
  EXPECT_EQ(flag[2].as_double(), -29.0);
  const Node player = (*see)[3][0];
  EXPECT_TRUE(player[1].is_string());
  EXPECT_EQ(player[1].text(), "Team A");
  EXPECT_TRUE(player[3].is_symbol("goalie"));
  EXPECT_EQ((*see)[4][0].head(), "b");
  EXPECT_EQ((*see)[4][1].as_double(), 1.5);
  // Texts are views into the datagram, not copies.
  const std::string_view team = player[1].text();
  EXPECT_GE(team.data(), text.data());
  EXPECT_LE(team.data() + team.size(), text.data() + text.size());
}

TEST(DocumentTest, ListsKeepTheirChildrenInOrderAroundNestedLists) {
  Document document;
  auto node = document.read_one("(a (b (c d) e) f (g) h)");
  ASSERT_TRUE(node);
  ASSERT_EQ(node->size(), 5u);
  EXPECT_EQ((*node)[0].text(), "a");
  EXPECT_EQ((*node)[1].size(), 3u);
  EXPECT_EQ((*node)[1][1][1].text(), "d");
  EXPECT_EQ((*node)[1][2].text(), "e");
  EXPECT_EQ((*node)[2].text(), "f");
  EXPECT_EQ((*node)[3].head(), "g");
  EXPECT_EQ((*node)[4].text(), "h");
  EXPECT_EQ(write(*node), "(a (b (c d) e) f (g) h)");
}

TEST(DocumentTest, AtomsAnswerLikeValues) {
  Document document;
  auto node = document.read_one("(x \"12\" 12 1e3 () (\"s\"))");
  ASSERT_TRUE(node);
  EXPECT_EQ(node->head(), "x");
  EXPECT_FALSE((*node)[1].as_int());  // a string is not a number
  EXPECT_EQ((*node)[2].as_int(), 12);
  EXPECT_EQ((*node)[3].as_double(), 1000.0);
  EXPECT_FALSE((*node)[3].as_int());
  EXPECT_TRUE((*node)[4].is_list());
  EXPECT_EQ((*node)[4].size(), 0u);
  EXPECT_EQ((*node)[4].head(), "");
  EXPECT_EQ((*node)[5].head(), "");  // a list starting with a string has no head
  EXPECT_EQ((*node)[4].text(), "");
  EXPECT_EQ((*node)[2].size(), 0u);
  EXPECT_FALSE(node->as_double());
}

TEST(DocumentTest, ToValueCopiesWhatReadOneReads) {
  const std::string_view texts[] = {
           "(sense_body 0 (view_mode high normal) (stamina 8000 1 130600) (speed 0 0))",
           "(hear 10 -30 our 3 \"hi there\")",
           "(ok clang (ver 7 8))",
           "atom",
           "(a ((b)) \"\" c)",
           std::string_view("(trailing nuls)\0\0", 17),
       };
  for (const std::string_view text : texts) {
    Document document;
    auto node = document.read_one(text);
    ASSERT_TRUE(node) << text;
    auto value = read_one(text);
    ASSERT_TRUE(value) << text;
    EXPECT_EQ(node->to_value(), *value) << text;
    EXPECT_EQ(write(*node), write(*value)) << text;
  }
}

TEST(DocumentTest, ReadsEveryTopLevelExpression) {
  Document document;
  ASSERT_TRUE(document.read_all(" (turn_neck 30)(kick 50 0) done (say \"hi\") "));
  ASSERT_EQ(document.root_count(), 4u);
  EXPECT_EQ(document.root(0).head(), "turn_neck");
  EXPECT_EQ(document.root(1)[2].as_int(), 0);
  EXPECT_TRUE(document.root(2).is_symbol("done"));
  EXPECT_EQ(document.root(3)[1].text(), "hi");
  auto one = document.read_one("(a)(b)");
  ASSERT_FALSE(one);
  EXPECT_EQ(one.error().message, "expected one expression, found 2");
  EXPECT_EQ(document.root_count(), 0u);
}

TEST(DocumentTest, ANewReadReplacesTheLastAndAFailedOneHoldsNothing) {
  Document document;
  ASSERT_TRUE(document.read_one("(first (long list of atoms) 1 2 3)"));
  auto second = document.read_one("(b 2)");
  ASSERT_TRUE(second);
  EXPECT_EQ(write(*second), "(b 2)");
  ASSERT_EQ(document.root_count(), 1u);

  auto broken = document.read_all("(ok (a b)");
  ASSERT_FALSE(broken);
  EXPECT_EQ(broken.error().offset, 0u);
  EXPECT_EQ(document.root_count(), 0u);

  auto third = document.read_one("(c \"x y\")");
  ASSERT_TRUE(third);
  EXPECT_EQ(write(*third), "(c \"x y\")");
}

TEST(DocumentTest, FailsWhereTheReaderFails) {
  struct Case {
    std::string_view text;
    std::size_t offset;
    std::string message;
  };
  const Case cases[] = {
      {"(a b", 0, "unbalanced '(': no matching ')'"},
      {"(a) )", 4, "unexpected ')'"},
      {"(say \"hi)", 5, "unterminated string"},
      {std::string_view("(a \0 b)", 7), 3, "NUL byte inside the message"},
      {std::string_view("(say \"a\0b\")", 11), 5, "NUL byte inside a string"},
  };
  for (const Case& c : cases) {
    Document document;
    auto read = document.read_all(c.text);
    ASSERT_FALSE(read) << c.text;
    EXPECT_EQ(read.error().offset, c.offset) << c.text;
    EXPECT_EQ(read.error().message, c.message) << c.text;
  }
  ReadLimits shallow;
  shallow.max_depth = 2;
  Document document;
  auto deep = document.read_one("(a (b (c)))", shallow);
  ASSERT_FALSE(deep);
  EXPECT_EQ(deep.error().message, "nested deeper than 2");
  EXPECT_EQ(deep.error().offset, 6u);
  ReadLimits tight;
  tight.max_nodes = 4;
  auto many = document.read_one("(a b c d e)", tight);
  ASSERT_FALSE(many);
  EXPECT_EQ(many.error().message, "more than 4 nodes");
  tight.max_bytes = 3;
  auto long_text = document.read_one("(a b)", tight);
  ASSERT_FALSE(long_text);
  EXPECT_EQ(long_text.error().offset, 3u);
}

}  // namespace
}  // namespace hamr::rcss::sexpr
