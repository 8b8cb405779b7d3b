#include "server/net/target.hpp"

#include <gtest/gtest.h>

namespace hamr::server::net {
namespace {

TEST(TargetTest, SplitsPathSegmentsAndQuery) {
  const auto target = parse_target("/api/v1/matches/7?status=running&limit=10");
  ASSERT_TRUE(target.has_value()) << target.error();
  EXPECT_EQ(target->path, "/api/v1/matches/7");
  EXPECT_EQ(target->segments, (std::vector<std::string>{"api", "v1", "matches", "7"}));
  ASSERT_EQ(target->query.size(), 2U);
  EXPECT_EQ(target->query_value("status"), "running");
  EXPECT_EQ(target->query_value("limit"), "10");
  EXPECT_FALSE(target->query_value("offset").has_value());
}

TEST(TargetTest, RootHasNoSegmentsAndEmptySegmentsStay) {
  EXPECT_TRUE(parse_target("/")->segments.empty());
  EXPECT_EQ(parse_target("/a//b/")->segments, (std::vector<std::string>{"a", "", "b", ""}));
}

TEST(TargetTest, DecodesPercentEscapesPerSegment) {
  const auto target = parse_target("/files/a%2Fb/%41%62?q=a+b%26c&x=%7e");
  ASSERT_TRUE(target.has_value());
  EXPECT_EQ(target->segments, (std::vector<std::string>{"files", "a/b", "Ab"}));
  EXPECT_EQ(target->query_value("q"), "a b&c");
  EXPECT_EQ(target->query_value("x"), "~");
}

TEST(TargetTest, PlusIsLiteralInThePath) {
  EXPECT_EQ(parse_target("/a+b")->segments.front(), "a+b");
}

TEST(TargetTest, KeepsRepeatedAndValuelessParameters) {
  const auto target = parse_target("/x?a=1&a=2&flag&&b=");
  ASSERT_TRUE(target.has_value());
  ASSERT_EQ(target->query.size(), 4U);
  EXPECT_EQ(target->query[0], (std::pair<std::string, std::string>{"a", "1"}));
  EXPECT_EQ(target->query[1], (std::pair<std::string, std::string>{"a", "2"}));
  EXPECT_EQ(target->query_value("flag"), "");
  EXPECT_EQ(target->query_value("b"), "");
}

TEST(TargetTest, IgnoresFragment) {
  const auto target = parse_target("/page?x=1#top");
  ASSERT_TRUE(target.has_value());
  EXPECT_EQ(target->query_value("x"), "1");
}

TEST(TargetTest, RejectsBadEscapesNulAndNonOriginForm) {
  EXPECT_FALSE(parse_target("/a%2").has_value());
  EXPECT_FALSE(parse_target("/a%").has_value());
  EXPECT_FALSE(parse_target("/a%zz").has_value());
  EXPECT_FALSE(parse_target("/a%00b").has_value());
  EXPECT_FALSE(parse_target("/x?q=%0").has_value());
  EXPECT_FALSE(parse_target("/x?q%00=1").has_value());
  EXPECT_FALSE(parse_target(std::string_view("/a\0b", 4)).has_value());
  EXPECT_FALSE(parse_target("http://host/a").has_value());
  EXPECT_FALSE(parse_target("").has_value());
  EXPECT_FALSE(parse_target("/" + std::string(9000, 'a')).has_value());
}

TEST(TargetTest, PercentDecodeReportsWhy) {
  EXPECT_EQ(percent_decode("a%20b", false).value(), "a b");
  EXPECT_EQ(percent_decode("a+b", true).value(), "a b");
  EXPECT_EQ(percent_decode("a+b", false).value(), "a+b");
  EXPECT_EQ(percent_decode("%4", false).error(), "truncated percent escape");
  EXPECT_EQ(percent_decode("%G1", false).error(), "bad percent escape");
  EXPECT_EQ(percent_decode("%00", false).error(), "NUL byte");
}

}  // namespace
}  // namespace hamr::server::net
