#include "server/experiment/kill_summary.hpp"

#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "server/experiment/report_html.hpp"

namespace hamr::server::experiment {
namespace {

using nlohmann::json;

json killing_arm(const std::string& name, const std::string& architecture, int k,
                 bool studied_left = true) {
  json studied = {{"name", "Studied"}, {"architecture", architecture}};
  json opponent = {{"name", "Reactive"}, {"architecture", "reactive"}};
  return {{"name", name},
          {"left", studied_left ? studied : opponent},
          {"right", studied_left ? opponent : studied},
          {"faults", {{"kill", {{"cycle", 1000}, {"count", k}}}}}};
}

json report_arm(json goal_diffs, long long injected, long long completed, json delays,
                long long not_reawarded) {
  return {{"goal_diffs", std::move(goal_diffs)},
          {"outcomes",
           {{"tasks_injected", injected},
            {"tasks_completed", completed},
            {"reawarded_after_cycles", std::move(delays)},
            {"kills_not_reawarded", not_reawarded}}}};
}

TEST(KillSummaryTest, PoolsTheArmsOfOneArchitectureAndKAndOrdersByK) {
  const json plan = {{"studied", "Studied"},
                     {"arms",
                      {killing_arm("lma-k2", "lma", 2), killing_arm("hamr-k1", "hamr", 1),
                       killing_arm("hamr-k0", "hamr", 0),
                       killing_arm("hamr-k1-right", "hamr", 1, false),
                       {{"name", "no-faults"}, {"left", {{"name", "Studied"}}}}}}};
  const json arms = {report_arm({-2, 0}, 2, 1, {30, 10}, 0),
                     report_arm({1, 2, 3}, 3, 3, {40, 20, 60}, 0),
                     report_arm({1}, 1, 1, json::array(), 0),
                     report_arm({-1}, 1, 0, {50}, 1),
                     report_arm({5}, 0, 0, json::array(), 0)};
  const json rows = kill_summary(plan, arms);
  ASSERT_EQ(rows.size(), 3U) << rows.dump();
  // lma is met first; hamr's k = 0 before its k = 1.
  EXPECT_EQ(rows[0]["architecture"], "lma");
  EXPECT_EQ(rows[1]["architecture"], "hamr");
  EXPECT_EQ(rows[1]["k"], 0);
  EXPECT_TRUE(rows[1]["median_reaward_cycles"].is_null());
  const json& k1 = rows[2];
  EXPECT_EQ(k1["k"], 1);
  EXPECT_EQ(k1["arms"], json({"hamr-k1", "hamr-k1-right"}));
  EXPECT_EQ(k1["n"], 4);
  EXPECT_DOUBLE_EQ(k1["mean_goal_diff"].get<double>(), 5.0 / 4.0);
  EXPECT_DOUBLE_EQ(k1["task_completion"].get<double>(), 3.0 / 4.0);
  EXPECT_DOUBLE_EQ(k1["median_reaward_cycles"].get<double>(), 45.0);  // of 20, 40, 50, 60
  EXPECT_EQ(k1["kills_not_reawarded"], 1);
  EXPECT_DOUBLE_EQ(rows[0]["median_reaward_cycles"].get<double>(), 20.0);
  EXPECT_DOUBLE_EQ(rows[0]["task_completion"].get<double>(), 0.5);
  // No arm said how many messages it sent: none for the pool either.
  EXPECT_TRUE(k1["studied_messages_per_game"].is_null()) << k1.dump();
}

// The messages per k: the studied team's per-game means of the pooled arms,
// weighted by their finished games.
TEST(KillSummaryTest, PoolsTheStudiedTeamsMessagesPerGame) {
  const json plan = {{"studied", "Studied"},
                     {"arms", {killing_arm("hamr-k2", "hamr", 2),
                               killing_arm("hamr-k2-right", "hamr", 2, false),
                               killing_arm("hamr-k3", "hamr", 3)}}};
  json left = report_arm({1, 2, 3}, 0, 0, json::array(), 0);
  left["outcomes"]["studied_messages_per_game"] = {{"sent", 100.0}, {"heard", 300.0}, {"blocked", 10.0}};
  json right = report_arm({0}, 0, 0, json::array(), 0);
  right["outcomes"]["studied_messages_per_game"] = {{"sent", 200.0}, {"heard", 100.0}, {"blocked", 30.0}};
  json none = report_arm(json::array(), 0, 0, json::array(), 0);
  none["outcomes"]["studied_messages_per_game"] = {{"sent", nullptr}, {"heard", nullptr}, {"blocked", nullptr}};
  const json rows = kill_summary(plan, json::array({left, right, none}));
  ASSERT_EQ(rows.size(), 2U) << rows.dump();
  const json& k2 = rows[0]["studied_messages_per_game"];
  EXPECT_DOUBLE_EQ(k2["sent"].get<double>(), (3 * 100.0 + 200.0) / 4);
  EXPECT_DOUBLE_EQ(k2["heard"].get<double>(), (3 * 300.0 + 100.0) / 4);
  EXPECT_DOUBLE_EQ(k2["blocked"].get<double>(), (3 * 10.0 + 30.0) / 4);
  // An arm without finished games has no messages to pool.
  EXPECT_TRUE(rows[1]["studied_messages_per_game"].is_null()) << rows.dump();
  const json report = {{"experiment", {{"plan", plan}}}, {"arms", json::array({left, right, none})},
                       {"by_kills", rows}};
  EXPECT_NE(report_html(report).find("<td>125 / 250 / 15</td></tr>"), std::string::npos)
      << report_html(report);
}

TEST(KillSummaryTest, IsEmptyWithoutKillsAndThePageThenHasNoRobustnessTable) {
  const json plan = {{"studied", "HAMR"}, {"arms", {{{"name", "aa"}}}}};
  const json arms = {report_arm({0, 1}, 0, 0, json::array(), 0)};
  EXPECT_TRUE(kill_summary(plan, arms).empty());
  const json report = {{"experiment", {{"plan", plan}}}, {"arms", arms}, {"by_kills", json::array()}};
  EXPECT_EQ(report_html(report).find("<table class=\"kills\">"), std::string::npos);
}

TEST(KillSummaryTest, ThePageShowsOneRowPerK) {
  const json plan = {{"studied", "Studied"},
                     {"arms", {killing_arm("hamr-<k0>", "hamr", 0), killing_arm("hamr-k3", "hamr", 3)}}};
  const json arms = {report_arm({1, 1}, 2, 2, json::array(), 0),
                     report_arm({-1, -3}, 2, 1, {12, 30}, 1)};
  const json report = {{"experiment", {{"plan", plan}}},
                       {"arms", arms},
                       {"by_kills", kill_summary(plan, arms)}};
  const std::string html = report_html(report);
  ASSERT_NE(html.find("<table class=\"kills\">"), std::string::npos) << html;
  EXPECT_NE(html.find("<td class=\"name\">hamr</td><td>3</td><td class=\"name\">hamr-k3</td>"
                      "<td>2</td><td>-2.000</td><td>0.500</td><td>21.0</td><td>1</td>"),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("hamr-&lt;k0&gt;"), std::string::npos);
}

}  // namespace
}  // namespace hamr::server::experiment
