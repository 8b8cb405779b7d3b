// Shards end to end (issue 14): two `hamr-manager run-shard` processes play
// the two shards of a small plan (3 v 3, 5-s halves) headless into bundles,
// a real hamr-manager imports them over the API — the experiment finished,
// every game with its plan seed and side, its match and history and game
// log there — and a second import changes nothing. The report equality
// itself is the unit test's (bundle_import_test.cpp): whether two plays of
// a game are equal is the simulator's and the agents' (docs/bundles.md).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "tests/server/app/manager_process.hpp"

namespace hamr::server::app {
namespace {

using namespace test;

json small_plan() {
  json arms = json::array();
  for (int a = 0; a < 2; ++a) {
    arms.push_back({{"name", "arm-" + std::to_string(a)},
                    {"games", 2},
                    {"server", {{"half_time", 5}}},
                    {"left", {{"name", "HAMR"}, {"players", 3}}},
                    {"right", {{"name", "Reactive"}, {"architecture", "reactive"},
                               {"players", 3}}}});
  }
  return {{"name", "small"}, {"studied", "HAMR"}, {"seed", 7}, {"arms", arms}};
}

// Runs `hamr-manager run-shard ARGS`; its exit status and what it printed
// on stdout (its errors go to the test's stderr).
std::pair<int, std::string> run_shard(const std::vector<std::string>& args) {
  std::vector<std::string> argv = {HAMR_MANAGER_PATH, "run-shard", "--sim", HAMR_SIM_PATH,
                                   "--agent", HAMR_AGENT_PATH};
  argv.insert(argv.end(), args.begin(), args.end());
  auto child = test_support::ChildProcess::spawn(argv);
  if (!child) {
    return {-1, "cannot start"};
  }
  const auto status = child->wait(180s);
  return {status.value_or(-1), child->read_rest(1s)};
}

TEST(ShardRunTest, TwoShardsPlayedApartAndImportedAreTheWholeExperiment) {
  Scratch scratch;
  const auto plan_file = scratch.path() / "plan.json";
  std::ofstream(plan_file) << small_plan().dump();
  std::vector<std::string> bundles;
  for (int shard = 0; shard < 2; ++shard) {
    const auto out = scratch.path() / ("shard-" + std::to_string(shard));
    const auto [status, output] =
        run_shard({"--plan", plan_file.string(), "--shard", std::to_string(shard), "--of", "2",
                   "--out", out.string(), "--port-base",
                   std::to_string(port_base() + 12 + shard * 6), "--port-blocks", "2"});
    ASSERT_EQ(status, 0) << output;
    EXPECT_NE(output.find("2 of 2 games finished"), std::string::npos) << output;
    EXPECT_TRUE(std::filesystem::exists(out / "manifest.json"));
    EXPECT_FALSE(std::filesystem::exists(out / "bundle.sqlite-wal"));
    bundles.push_back(out.string());
  }
  // A second run into a bundle directory is refused.
  EXPECT_EQ(run_shard({"--plan", plan_file.string(), "--shard", "0", "--of", "2", "--out",
                       bundles[0]})
                .first,
            2);

  auto manager = ManagerProcess::start(scratch);
  ASSERT_TRUE(manager);
  const json body = {{"bundles", bundles}};
  auto [status, imported] = manager->call("POST", "/api/v1/experiments/import", body.dump());
  ASSERT_EQ(status, 200) << imported.dump();
  EXPECT_TRUE(imported.value("created", false));
  const auto& experiment = imported["experiment"];
  EXPECT_EQ(experiment.value("status", ""), "finished") << imported.dump();
  EXPECT_EQ(experiment["progress"].value("finished", 0), 4) << imported.dump();
  for (const auto& bundle : imported["bundles"]) {
    EXPECT_EQ(bundle.value("imported", 0), 2) << imported.dump();
  }

  // Each game as the plan derives it, and its match, history and log here.
  const std::string target = "/api/v1/experiments/" + std::to_string(experiment.value("id", 0));
  const auto games = manager->call("GET", target).second;
  ASSERT_EQ(games["games"].size(), 4U) << games.dump();
  std::map<std::pair<int, int>, std::int64_t> seeds;
  for (const auto& game : games["games"]) {
    EXPECT_EQ(game.value("state", ""), "finished");
    EXPECT_EQ(game.value("studied_side", ""), game.value("game", 0) % 2 == 0 ? "left" : "right");
    const std::string match = "/api/v1/matches/" + std::to_string(game.value("match", 0));
    const auto object = manager->call("GET", match).second;
    EXPECT_EQ(object.value("status", ""), "finished") << object.dump();
    EXPECT_EQ(object["config"]["server"].value("seed", -1), game.value("seed", -2));
    EXPECT_GT(manager->call("GET", match + "/events").second.value("total", 0), 0);
    EXPECT_FALSE(manager->text(match + "/log.rcg").empty());
    seeds[{game.value("arm", 0), game.value("game", 0)}] = game.value("seed", 0);
  }
  EXPECT_EQ(seeds.size(), 4U);

  // Again: nothing new.
  auto [again_status, again] = manager->call("POST", "/api/v1/experiments/import", body.dump());
  ASSERT_EQ(again_status, 200) << again.dump();
  EXPECT_FALSE(again.value("created", true));
  for (const auto& bundle : again["bundles"]) {
    EXPECT_EQ(bundle.value("imported", -1), 0);
    EXPECT_EQ(bundle.value("already", -1), 2);
  }
  EXPECT_EQ(manager->call("GET", "/api/v1/matches").second.value("total", 0), 4);

  // A local run of the same plan plays the same games with the same seeds.
  auto [created, local] =
      manager->call("POST", "/api/v1/experiments", json{{"plan", small_plan()}}.dump());
  ASSERT_EQ(created, 201) << local.dump();
  for (const auto& game : local["games"]) {
    EXPECT_EQ(game.value("seed", 0), (seeds[{game.value("arm", 0), game.value("game", 0)}]));
  }
  EXPECT_EQ(manager->call("POST", "/api/v1/experiments/" +
                                      std::to_string(local.value("id", 0)) + "/stop")
                .first,
            202);
}

// A plan whose arm names an external team of a teams file ({"team":
// "scripted"}: the suite's scripted team wrapped as a command, as
// docs/opponents.md registers HELIOS) plays as a shard given --teams, and
// its bundle imports into a manager that has no teams file (the plan keeps
// the spec inline). Without --teams the shard refuses the plan, naming the
// unknown team.
TEST(ShardRunTest, AShardOfAPlanNamingAnExternalTeamPlaysWithTheTeamsFile) {
  Scratch scratch;
  const auto teams_file = scratch.path() / "teams.json";
  std::ofstream(teams_file)
      << json{{"scripted",
               {{"kind", "command"},
                {"name", "Scripted"},
                {"players", 2},
                {"argv", {"/bin/sh", HAMR_TEST_TEAM_START, HAMR_TEST_TEAM_PATH, "{team}",
                          "{port}", "2"}}}}}
             .dump();
  const json plan = {{"name", "vs-scripted"},
                     {"studied", "HAMR"},
                     {"seed", 11},
                     {"parallel", 1},
                     {"arms",
                      {{{"name", "vs-scripted"},
                        {"games", 2},
                        {"server", {{"half_time", 5}}},
                        {"left", {{"name", "HAMR"}, {"players", 2}}},
                        {"right", {{"team", "scripted"}}}}}}};
  const auto plan_file = scratch.path() / "plan.json";
  std::ofstream(plan_file) << plan.dump();
  const auto out = scratch.path() / "shard-0";
  const std::vector<std::string> shard = {
      "--plan", plan_file.string(), "--shard", "0", "--of", "1", "--out", out.string(),
      "--port-base", std::to_string(port_base() + 12), "--port-blocks", "2"};

  EXPECT_EQ(run_shard(shard).first, 2);
  EXPECT_FALSE(std::filesystem::exists(out / "bundle.sqlite"));

  std::vector<std::string> with_teams = shard;
  with_teams.insert(with_teams.end(), {"--teams", teams_file.string()});
  const auto [status, output] = run_shard(with_teams);
  ASSERT_EQ(status, 0) << output;
  EXPECT_NE(output.find("2 of 2 games finished"), std::string::npos) << output;

  auto manager = ManagerProcess::start(scratch);
  ASSERT_TRUE(manager);
  auto [imported_status, imported] = manager->call(
      "POST", "/api/v1/experiments/import", json{{"bundles", {out.string()}}}.dump());
  ASSERT_EQ(imported_status, 200) << imported.dump();
  EXPECT_EQ(imported["experiment"].value("status", ""), "finished") << imported.dump();
  const std::string target =
      "/api/v1/experiments/" + std::to_string(imported["experiment"].value("id", 0));
  const auto games = manager->call("GET", target).second;
  ASSERT_EQ(games["games"].size(), 2U) << games.dump();
  for (const auto& game : games["games"]) {
    EXPECT_EQ(game.value("state", ""), "finished") << games.dump();
    const auto match =
        manager->call("GET", "/api/v1/matches/" + std::to_string(game.value("match", 0))).second;
    // The studied team swaps sides game by game, and the scripted team with it.
    const std::string external = game.value("studied_side", "") == "left" ? "right" : "left";
    EXPECT_EQ(match[external].value("architecture", ""), "command") << match.dump();
    EXPECT_EQ(match[external].value("name", ""), "Scripted") << match.dump();
    EXPECT_EQ(match["config"][external].value("registered_as", ""), "scripted") << match.dump();
  }
}

TEST(ShardRunTest, APlanWithoutASeedIsRefused) {
  Scratch scratch;
  const auto plan_file = scratch.path() / "plan.json";
  json plan = small_plan();
  plan.erase("seed");
  std::ofstream(plan_file) << plan.dump();
  EXPECT_EQ(run_shard({"--plan", plan_file.string(), "--shard", "0", "--of", "2", "--out",
                       (scratch.path() / "out").string()})
                .first,
            2);
  EXPECT_FALSE(std::filesystem::exists(scratch.path() / "out" / "bundle.sqlite"));
}

}  // namespace
}  // namespace hamr::server::app
