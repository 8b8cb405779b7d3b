#include "server/api/list_query.hpp"

#include <gtest/gtest.h>

#include "tests/server/api/error_details.hpp"

namespace hamr::server::api {
namespace {

TEST(ListQueryTest, PagingDefaultsAndBounds) {
  auto none = parse_match_list_query({});
  ASSERT_TRUE(none);
  EXPECT_EQ(none->page.limit, 100);
  EXPECT_EQ(none->page.offset, 0);
  auto set = parse_match_list_query({{"limit", "1000"}, {"offset", "20"}, {"status", "running"}});
  ASSERT_TRUE(set);
  EXPECT_EQ(set->page.limit, 1000);
  EXPECT_EQ(set->page.offset, 20);
  EXPECT_EQ(set->filter.status, "running");
  auto bad = parse_match_list_query(
      {{"limit", "0"}, {"offset", "-1"}, {"status", "asleep"}, {"architecture", "subsumption"}});
  ASSERT_FALSE(bad);
  EXPECT_EQ(fields(bad.error()),
            (std::vector<std::string>{"limit", "offset", "status", "architecture"}));
  // An external team's side is stored as architecture command (issue 12).
  auto external = parse_match_list_query({{"architecture", "command"}});
  ASSERT_TRUE(external);
  EXPECT_EQ(external->filter.architecture, "command");
  EXPECT_EQ(message_of(bad.error(), "architecture"),
            "must be one of hamr, lma, reactive or command (an external team)");
  EXPECT_FALSE(parse_match_list_query({{"limit", "10x"}}));
  EXPECT_FALSE(parse_match_list_query({{"limit", ""}}));
}

TEST(ListQueryTest, UnknownParametersAreRefusedButTheTokenIsNot) {
  EXPECT_TRUE(parse_match_list_query({{"token", "secret"}}));
  auto unknown = parse_task_list_query({{"colour", "red"}});
  ASSERT_FALSE(unknown);
  EXPECT_EQ(fields(unknown.error()), std::vector<std::string>{"colour"});
  EXPECT_FALSE(parse_no_query({{"limit", "5"}}));
}

TEST(ListQueryTest, HistoryFilters) {
  auto query = parse_history_query(
      {{"robot", "left-4"}, {"from", "10"}, {"to", "10"}, {"kind", "goal"}, {"format", "csv"}},
      store::HistoryKind::Events);
  ASSERT_TRUE(query);
  EXPECT_EQ(query->filter.robot, "left-4");
  EXPECT_EQ(query->filter.from, 10);
  EXPECT_EQ(query->filter.to, 10);
  EXPECT_EQ(query->filter.kind, "goal");
  EXPECT_TRUE(query->csv);
  auto bad = parse_history_query({{"robot", "left-0"}, {"from", "20"}, {"to", "10"}},
                                 store::HistoryKind::Bids);
  ASSERT_FALSE(bad);
  EXPECT_EQ(fields(bad.error()), (std::vector<std::string>{"robot", "to"}));
}

TEST(ListQueryTest, DirectionOnlyForMessages) {
  auto messages = parse_history_query({{"direction", "blocked"}}, store::HistoryKind::Messages);
  ASSERT_TRUE(messages);
  EXPECT_EQ(messages->filter.direction, "blocked");
  EXPECT_FALSE(parse_history_query({{"direction", "loud"}}, store::HistoryKind::Messages));
  EXPECT_FALSE(parse_history_query({{"direction", "sent"}}, store::HistoryKind::Events));
}

TEST(ListQueryTest, SeriesWidthDirectionAndTheirBounds) {
  auto messages = parse_series_query({{"width", "7"}, {"direction", "heard"}},
                                     store::HistoryKind::Messages);
  ASSERT_TRUE(messages);
  EXPECT_EQ(messages->width, 7);
  EXPECT_EQ(messages->direction, "heard");
  EXPECT_EQ(parse_series_query({}, store::HistoryKind::Messages)->direction, "sent");
  auto bad = parse_series_query({{"width", "0"}, {"direction", "loud"}, {"from", "3"}},
                                store::HistoryKind::Messages);
  ASSERT_FALSE(bad);
  EXPECT_EQ(fields(bad.error()), (std::vector<std::string>{"from", "width", "direction"}));
  EXPECT_FALSE(parse_series_query({{"width", "2.5"}}, store::HistoryKind::Utilities));
  EXPECT_FALSE(parse_series_query({{"direction", "sent"}}, store::HistoryKind::Utilities));

  // Cycles 0..cycle in at most 1000 bins; by default in the console's 120.
  EXPECT_EQ(series_width({}, 0).value(), 1);
  EXPECT_EQ(series_width({}, 119).value(), 1);
  EXPECT_EQ(series_width({}, 120).value(), 2);
  EXPECT_EQ(series_width({}, 68836).value(), 574);
  EXPECT_EQ(series_width({.width = 1}, 999).value(), 1);
  auto narrow = series_width({.width = 1}, 1000);
  ASSERT_FALSE(narrow);
  EXPECT_EQ(message_of(narrow.error(), "width"),
            "must be at least 2: at most 1000 bins of cycles 0..1000");
  EXPECT_EQ(series_width({.width = 69}, 68836).value(), 69);
  EXPECT_FALSE(series_width({.width = 68}, 68836));
}

TEST(ListQueryTest, LogTail) {
  EXPECT_EQ(parse_log_tail({}).value(), 200);
  EXPECT_EQ(parse_log_tail({{"tail", "5"}}).value(), 5);
  EXPECT_FALSE(parse_log_tail({{"tail", "0"}}));
}

}  // namespace
}  // namespace hamr::server::api
