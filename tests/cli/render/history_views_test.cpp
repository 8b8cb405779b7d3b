#include "cli/render/history_views.hpp"

#include <gtest/gtest.h>

namespace hamr::cli::render {
namespace {

using nlohmann::json;

TEST(HistoryViewsTest, EventsWithPaging) {
  EXPECT_EQ(history("events", json::parse(R"({"items":[
      {"cycle":0,"robot":null,"kind":"match_started","data":{}},
      {"cycle":812,"robot":"left-7","kind":"robot_killed","data":{"signal":9,"requested":true}}],
      "total":40,"limit":2,"offset":10})")),
            "CYCLE  ROBOT   KIND           DATA\n"
            "    0  -       match_started  -\n"
            "  812  left-7  robot_killed   requested=yes signal=9\n"
            "rows 11-12 of 40 (--offset 12 for more)\n");
}

TEST(HistoryViewsTest, EachKindHasItsColumns) {
  EXPECT_EQ(history("utilities", json::parse(R"({"items":[{"cycle":12,"robot":"left-4",
      "what":"task","target":3,"utility":75.0,"wire":75}],"total":1,"limit":100,"offset":0})")),
            "CYCLE  ROBOT   WHAT  TARGET  UTILITY  WIRE\n"
            "   12  left-4  task       3     75.0    75\n");
  EXPECT_EQ(history("bids", json::parse(R"({"items":[{"cycle":12,"robot":"left-4","task":3,
      "bidder":6,"utility":80,"own":false}],"total":1,"limit":100,"offset":0})")),
            "CYCLE  ROBOT   TASK  BIDDER  UTILITY  OWN\n"
            "   12  left-4     3       6       80  no\n");
  EXPECT_EQ(history("awards", json::parse(R"({"items":[{"cycle":32,"robot":"left-4","task":3,
      "assignees":[6,7],"reassigned":true,"self":false}],"total":1,"limit":100,"offset":0})")),
            "CYCLE  ROBOT   TASK  ASSIGNEES  REASSIGNED  SELF\n"
            "   32  left-4     3  6,7        yes         no\n");
  EXPECT_EQ(history("messages", json::parse(R"({"items":[{"cycle":12,"robot":"left-4",
      "direction":"sent","layer":"coordinator","kind":"bid","text":"c4Bid375","from":null}],
      "total":1,"limit":100,"offset":0})")),
            "CYCLE  ROBOT   DIRECTION  LAYER        KIND  FROM  TEXT\n"
            "   12  left-4  sent       coordinator  bid      -  c4Bid375\n");
}

TEST(HistoryViewsTest, EmptyPagesAreSaidInWords) {
  EXPECT_EQ(history("utilities", json{{"items", json::array()}, {"total", 0}, {"offset", 0}}),
            "no utilities\n");
  EXPECT_EQ(history("bids", json{{"items", json::array()}, {"total", 4}, {"offset", 100}}),
            "no bids at offset 100 (total 4)\n");
}

}  // namespace
}  // namespace hamr::cli::render
