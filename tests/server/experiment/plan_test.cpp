#include "server/experiment/plan.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

namespace hamr::server::experiment {
namespace {

using nlohmann::json;

// The fields of a refused request's details.
std::vector<std::string> fields(const api::ApiError& error) {
  std::vector<std::string> names;
  for (const auto& detail : error.details) {
    names.push_back(detail.field);
  }
  return names;
}

json small_arm(const std::string& name, int games) {
  return {{"name", name},
          {"games", games},
          {"server", {{"half_time", 5}}},
          {"left", {{"name", "HAMR"}, {"players", 3}}},
          {"right", {{"name", "Reactive"}, {"architecture", "reactive"}, {"players", 3}}}};
}

TEST(PlanTest, TheAaPlanTakesItsOverridesForEveryArm) {
  auto plan = parse_experiment_request(
      json{{"plan", "aa"}, {"games", 4}, {"half_time", 20}, {"parallel", 2}, {"seed", 7}}, 99, 1);
  ASSERT_TRUE(plan) << plan.error().to_json().dump();
  EXPECT_EQ(plan->name, "aa");
  EXPECT_EQ(plan->studied, "HAMR");
  EXPECT_EQ(plan->seed, 7U);
  EXPECT_EQ(plan->parallel, 2);
  ASSERT_EQ(plan->arms.size(), 1U);
  EXPECT_EQ(plan->arms[0].games, 4);
  EXPECT_EQ(plan->arms[0].config.half_time, 20);
  EXPECT_EQ(plan->arms[0].config.left.architecture, match::Architecture::Hamr);
  EXPECT_EQ(plan->arms[0].config.right.architecture, match::Architecture::Hamr);
  // Without overrides: 30 full-length games, the defaults given.
  auto plain = parse_experiment_request(json{{"plan", "aa"}}, 99, 3);
  ASSERT_TRUE(plain);
  EXPECT_EQ(plain->arms[0].games, 30);
  EXPECT_EQ(plain->arms[0].config.half_time, 300);
  EXPECT_EQ(plain->seed, 99U);
  EXPECT_EQ(plain->parallel, 3);
}

// Table 5.2's seven LMA communication configurations, then the reactive
// base team, 30 games each: 240 games.
TEST(PlanTest, TheThesisChapterFivePlanIsTableFiveTwoAndTheReactiveTeam) {
  auto plan = parse_experiment_request(json{{"plan", "thesis-ch5"}}, 1, 1);
  ASSERT_TRUE(plan) << plan.error().to_json().dump();
  ASSERT_EQ(plan->arms.size(), 8U);
  const std::vector<std::vector<std::string>> layers = {
      {"controller", "sequencer", "deliberator"}, {"deliberator"}, {"sequencer"},
      {"controller"}, {"controller", "sequencer"}, {"controller", "deliberator"},
      {"sequencer", "deliberator"}};
  for (std::size_t a = 0; a < layers.size(); ++a) {
    const auto& config = plan->arms[a].config;
    EXPECT_EQ(config.left.architecture, match::Architecture::Hamr);
    EXPECT_EQ(config.right.architecture, match::Architecture::Lma);
    ASSERT_TRUE(config.right.comm_layers);
    EXPECT_EQ(*config.right.comm_layers, layers[a]) << a;
    EXPECT_EQ(plan->arms[a].games, 30);
  }
  EXPECT_EQ(plan->arms[7].config.right.architecture, match::Architecture::Reactive);
  EXPECT_EQ(plan_games(*plan).size(), 240U);
}

TEST(PlanTest, GameSeedsAreDerivedDeterministicallyAndSidesAlternate) {
  json document = {{"name", "small"}, {"studied", "Reactive"}, {"seed", 7},
                   {"arms", json::array({small_arm("a", 3), small_arm("b", 2)})}};
  auto plan = parse_plan_document(document, "", 1, 1);
  ASSERT_TRUE(plan) << plan.error().to_json().dump();
  const auto games = plan_games(*plan);
  ASSERT_EQ(games.size(), 5U);
  std::set<std::uint32_t> seeds;
  for (const auto& game : games) {
    EXPECT_EQ(game.seed, game_seed(7, game.arm, game.game));
    EXPECT_LE(game.seed, 2147483647U);
    seeds.insert(game.seed);
    EXPECT_EQ(game.studied_side, game.game % 2 == 0 ? rcss::Side::Left : rcss::Side::Right);
    const auto config = game_config(*plan, game);
    EXPECT_EQ(config.seed, game.seed);
    // The studied team (Reactive, the arm's right team) on its game's side.
    const auto& studied = game.studied_side == rcss::Side::Left ? config.left : config.right;
    EXPECT_EQ(studied.name, "Reactive");
    EXPECT_EQ(studied.architecture, match::Architecture::Reactive);
  }
  EXPECT_EQ(seeds.size(), games.size());
  EXPECT_NE(game_seed(8, 0, 0), game_seed(7, 0, 0));
  // The stored document reads back to the same games.
  auto again = parse_plan_document(plan_to_json(*plan), "plan", 1, 1);
  ASSERT_TRUE(again) << again.error().to_json().dump();
  EXPECT_EQ(plan_to_json(*again), plan_to_json(*plan));
}

TEST(PlanTest, ABadNamedRequestIsRefusedWithEveryFieldError) {
  auto refused = parse_experiment_request(
      json{{"plan", "nope"}, {"games", 0}, {"parallel", 0}, {"half_time", 0}, {"colour", 1}}, 1,
      1);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().status, 400U);
  EXPECT_EQ(refused.error().code, "request.invalid");
  const auto names = fields(refused.error());
  for (const char* field : {"plan", "games", "parallel", "half_time", "colour"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), field), names.end()) << field;
  }
  const auto plan = std::find_if(refused.error().details.begin(), refused.error().details.end(),
                                 [](const auto& detail) { return detail.field == "plan"; });
  ASSERT_NE(plan, refused.error().details.end());
  EXPECT_NE(plan->message.find("aa, robustness, thesis-ch5"), std::string::npos) << plan->message;
}

TEST(PlanTest, ABadDocumentIsRefusedWithEveryFieldError) {
  json bad_arm = small_arm("a", 0);
  bad_arm["right"]["architecture"] = "telepathy";
  bad_arm["server"]["seed"] = 3;
  json document = {{"name", "bad plan"},
                   {"studied", "Nobody"},
                   {"parallel", 0},
                   {"sides", "middle"},
                   {"arms", json::array({bad_arm, small_arm("a", 1)})}};
  auto refused = parse_experiment_request(json{{"plan", document}}, 1, 1);
  ASSERT_FALSE(refused);
  const auto names = fields(refused.error());
  for (const char* field :
       {"plan.name", "plan.parallel", "plan.sides", "plan.arms[0].games",
        "plan.arms[0].right.architecture", "plan.arms[0].server.seed", "plan.arms[1].name"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), field), names.end()) << field;
  }
  // The same document given by itself names its fields from the top.
  auto top = parse_experiment_request(document, 1, 1);
  ASSERT_FALSE(top);
  const auto top_names = fields(top.error());
  EXPECT_NE(std::find(top_names.begin(), top_names.end(), "arms[0].right.architecture"),
            top_names.end());
  // A studied team no arm has.
  json valid = {{"name", "x"}, {"studied", "Nobody"}, {"arms", json::array({small_arm("a", 1)})}};
  auto unstudied = parse_plan_document(valid, "", 1, 1);
  ASSERT_FALSE(unstudied);
  EXPECT_EQ(fields(unstudied.error()), std::vector<std::string>{"studied"});
}

// The robustness plan: per architecture, k = 0..4 studied robots killed at
// cycle 1000 after a task injected at cycle 900.
TEST(PlanTest, TheRobustnessPlanKillsZeroToFourRobotsAfterATask) {
  auto plan = parse_experiment_request(json{{"plan", "robustness"}}, 5, 1);
  ASSERT_TRUE(plan) << plan.error().to_json().dump();
  ASSERT_EQ(plan->arms.size(), 10U);
  for (std::size_t a = 0; a < plan->arms.size(); ++a) {
    const auto& arm = plan->arms[a];
    const auto& studied = arm.config.left;
    EXPECT_EQ(studied.name, "Studied");
    EXPECT_EQ(studied.architecture, a < 5 ? match::Architecture::Hamr : match::Architecture::Lma);
    ASSERT_TRUE(arm.faults.task && arm.faults.kill);
    EXPECT_EQ(arm.faults.task->cycle, 900);
    EXPECT_EQ(arm.faults.kill->cycle, 1000);
    EXPECT_EQ(arm.faults.kill->count, static_cast<int>(a % 5));
  }
  // Drawn kills: k different field players, the same for the same game.
  for (const auto& game : plan_games(*plan)) {
    const auto targets = kill_targets(*plan, game);
    EXPECT_EQ(targets.size(), static_cast<std::size_t>(game.arm % 5));
    EXPECT_EQ(targets, kill_targets(*plan, game));
    EXPECT_EQ(std::set<int>(targets.begin(), targets.end()).size(), targets.size());
    for (const int unum : targets) {
      EXPECT_GE(unum, 2);
      EXPECT_LE(unum, 11);
    }
  }
  // The faults survive the stored document.
  auto again = parse_plan_document(plan_to_json(*plan), "plan", 1, 1);
  ASSERT_TRUE(again) << again.error().to_json().dump();
  EXPECT_EQ(plan_to_json(*again), plan_to_json(*plan));
}

TEST(PlanTest, BadFaultsAreRefusedWithEveryFieldError) {
  json arm = small_arm("a", 1);
  arm["faults"] = {{"task", {{"cycle", 50}, {"kind", "levitate"}, {"side", "left"}}},
                   {"kill", {{"cycle", 40}, {"count", 3}}},
                   {"flood", true}};
  json other = small_arm("b", 1);
  other["faults"] = {{"kill", {{"cycle", 10}, {"count", 1}, {"robots", json::array({2, 2})}}}};
  json document = {{"name", "x"}, {"studied", "HAMR"}, {"arms", json::array({arm, other})}};
  auto refused = parse_plan_document(document, "", 1, 1);
  ASSERT_FALSE(refused);
  const auto names = fields(refused.error());
  for (const char* field :
       {"arms[0].faults.flood", "arms[0].faults.task.kind", "arms[0].faults.task.side",
        "arms[0].faults.task.cycle", "arms[1].faults.kill.robots"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), field), names.end())
        << field << " in " << refused.error().to_json().dump();
  }
  // More kills than the studied team has field players (3 v 3: two).
  json too_many = small_arm("a", 1);
  too_many["faults"] = {{"kill", {{"cycle", 40}, {"count", 3}}}};
  auto oversized = parse_plan_document(
      json{{"name", "x"}, {"studied", "HAMR"}, {"arms", json::array({too_many})}}, "", 1, 1);
  ASSERT_FALSE(oversized);
  EXPECT_EQ(fields(oversized.error()), std::vector<std::string>{"arms[0].faults.kill"});
}

// The issue's own example: thesis-ch5 with games and half_time for every
// arm, parallel and seed.
TEST(PlanTest, TheThesisPlanTakesTheIssuesOverrides) {
  auto plan = parse_experiment_request(
      json::parse(R"({"plan":"thesis-ch5","games":30,"half_time":300,"parallel":2,"seed":7})"), 1,
      1);
  ASSERT_TRUE(plan) << plan.error().to_json().dump();
  EXPECT_EQ(plan->parallel, 2);
  EXPECT_EQ(plan->seed, 7U);
  for (const auto& arm : plan->arms) {
    EXPECT_EQ(arm.games, 30) << arm.name;
    EXPECT_EQ(arm.config.half_time, 300) << arm.name;
  }
}

// Plans are data: every ready-made plan is a document that parses, and the
// normalised document the API returns reads back to the same plan.
TEST(PlanTest, EveryReadyMadePlanIsADocumentThatReadsBack) {
  for (const auto& name : ready_made_plan_names()) {
    const auto document = ready_made_plan(name);
    ASSERT_TRUE(document) << name;
    auto plan = parse_plan_document(*document, "", 3, 1);
    ASSERT_TRUE(plan) << name << ": " << plan.error().to_json().dump();
    EXPECT_EQ(plan->name, name);
    auto again = parse_plan_document(plan_to_json(*plan), "plan", 1, 1);
    ASSERT_TRUE(again) << name << ": " << again.error().to_json().dump();
    EXPECT_EQ(plan_to_json(*again), plan_to_json(*plan)) << name;
  }
  EXPECT_FALSE(ready_made_plan("nope"));
}

// Roles chosen: an arm's listed robots are the ones killed, in every game.
TEST(PlanTest, ListedKillTargetsAreKilledInEveryGame) {
  json arm = small_arm("a", 2);
  arm["faults"] = {{"kill", {{"cycle", 40}, {"count", 2}, {"robots", json::array({3, 2})}}}};
  auto plan = parse_plan_document(
      json{{"name", "x"}, {"studied", "HAMR"}, {"arms", json::array({arm})}}, "", 1, 1);
  ASSERT_TRUE(plan) << plan.error().to_json().dump();
  for (const auto& game : plan_games(*plan)) {
    EXPECT_EQ(kill_targets(*plan, game), (std::vector<int>{3, 2}));
  }
}

// A plan without `parallel` runs half the machine's cores at a time (a game
// keeps two busy), at least one and at most the largest parallel allowed.
TEST(PlanTest, TheDefaultParallelIsHalfTheCoresWithinItsRange) {
  EXPECT_EQ(default_parallel(0), 1);  // hardware_concurrency() unknown
  EXPECT_EQ(default_parallel(1), 1);
  EXPECT_EQ(default_parallel(2), 1);
  EXPECT_EQ(default_parallel(3), 1);
  EXPECT_EQ(default_parallel(8), 4);
  EXPECT_EQ(default_parallel(32), kMaxParallel);
  EXPECT_EQ(default_parallel(128), kMaxParallel);
}

// Issue 12: an arm may name a team of the teams file; the plan keeps its
// spec inline, and a task cannot be a fault of an external studied team.
TEST(PlanTest, AnArmMayNameATeamOfTheTeamsFile) {
  auto teams = api::parse_team_catalog(json::parse(
      R"({"helios":{"kind":"command","name":"HELIOS","argv":["/opt/helios/start.sh","-p","{port}"]}})"));
  ASSERT_TRUE(teams) << teams.error().message;
  json arm = small_arm("vs-helios", 2);
  arm["right"] = {{"team", "helios"}};
  auto plan = parse_experiment_request(json{{"name", "helios"}, {"arms", json::array({arm})}}, 1,
                                       1, *teams);
  ASSERT_TRUE(plan) << plan.error().message;
  ASSERT_TRUE(plan->arms[0].config.right.command);
  EXPECT_EQ(plan->arms[0].config.right.name, "HELIOS");
  const json document = plan_to_json(*plan);
  EXPECT_EQ(document["arms"][0]["right"].value("registered_as", ""), "helios");
  auto again = parse_plan_document(document, "plan", 1, 1);
  ASSERT_TRUE(again) << again.error().message;
  EXPECT_EQ(plan_to_json(*again), document);
  json studied = arm;
  studied["faults"] = {{"task", {{"cycle", 10}, {"kind", "intercept"}}}};
  auto refused = parse_experiment_request(
      json{{"name", "helios"}, {"studied", "HELIOS"}, {"arms", json::array({studied})}}, 1, 1,
      *teams);
  ASSERT_FALSE(refused);
  EXPECT_EQ(fields(refused.error()), std::vector<std::string>{"arms[0].faults.task"});
  auto unknown = parse_experiment_request(json{{"name", "helios"}, {"arms", json::array({arm})}},
                                          1, 1);
  ASSERT_FALSE(unknown);
  EXPECT_EQ(fields(unknown.error()), std::vector<std::string>{"arms[0].right.team"});
}

}  // namespace
}  // namespace hamr::server::experiment
