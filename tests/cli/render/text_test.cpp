#include "cli/render/text.hpp"

#include <gtest/gtest.h>

namespace hamr::cli::render {
namespace {

using nlohmann::json;

TEST(TextTest, CellsReadTheSameEverywhere) {
  EXPECT_EQ(cell(json()), "-");
  EXPECT_EQ(cell(json("x")), "x");
  EXPECT_EQ(cell(json(true)), "yes");
  EXPECT_EQ(cell(json(false)), "no");
  EXPECT_EQ(cell(json(42)), "42");
  EXPECT_EQ(cell(json(-3)), "-3");
  EXPECT_EQ(cell(json(7800.0)), "7800.0");
  EXPECT_EQ(cell(json(0.26)), "0.3");
  EXPECT_EQ(cell(json::array({6, 9})), "6,9");
  EXPECT_EQ(cell(json::array()), "-");
  EXPECT_EQ(cell(json{{"unum", 9}, {"b", "x"}}), "b=x unum=9");
  EXPECT_EQ(cell(json::object()), "-");
}

TEST(TextTest, FieldIsADashWhenMissing) {
  EXPECT_EQ(field(json{{"a", 1}}, "a"), "1");
  EXPECT_EQ(field(json{{"a", 1}}, "b"), "-");
  EXPECT_EQ(field(json(3), "a"), "-");
}

TEST(TextTest, CyclesShowTheMatchClock) {
  EXPECT_EQ(cycle_clock(json(0)), "0 (0:00)");
  EXPECT_EQ(cycle_clock(json(1234)), "1234 (2:03)");
  EXPECT_EQ(cycle_clock(json(6000)), "6000 (10:00)");
  EXPECT_EQ(cycle_clock(json()), "-");
}

TEST(TextTest, TimestampsAndDurations) {
  EXPECT_EQ(timestamp(json("2026-12-15T02:00:00Z")), "2026-12-15 02:00:00 UTC");
  EXPECT_EQ(timestamp(json()), "-");
  EXPECT_EQ(timestamp(json("yesterday")), "yesterday");
  EXPECT_EQ(seconds_between(json("2026-12-15T23:59:50Z"), json("2026-12-16T00:01:00Z")), 70);
  EXPECT_FALSE(seconds_between(json("2026-12-15T23:59:50Z"), json()));
  EXPECT_EQ(duration(45), "45s");
  EXPECT_EQ(duration(303), "5m 03s");
  EXPECT_EQ(duration(7269), "2h 01m 09s");
}

TEST(TextTest, TeamsAndKeyValues) {
  EXPECT_EQ(team(json{{"name", "HAMR"}, {"architecture", "hamr"}}), "HAMR (hamr)");
  EXPECT_EQ(team(json{{"name", "HAMR"}}), "HAMR");
  EXPECT_EQ(key_values({{"a", "1"}, {"long key", "2"}}), "a         1\nlong key  2\n");
}

TEST(TextTest, PageFooterOnlyWhenThereIsMore) {
  EXPECT_EQ(page_footer(json{{"items", {1, 2}}, {"total", 2}, {"offset", 0}}), "");
  EXPECT_EQ(page_footer(json{{"items", {1, 2}}, {"total", 5}, {"offset", 0}}),
            "rows 1-2 of 5 (--offset 2 for more)\n");
  EXPECT_EQ(page_footer(json{{"items", {1}}, {"total", 5}, {"offset", 4}}), "rows 5-5 of 5\n");
}

}  // namespace
}  // namespace hamr::cli::render
