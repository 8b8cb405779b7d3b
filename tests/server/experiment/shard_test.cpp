// Shard splitting, plan digests and bundle manifests (docs/bundles.md).
#include "server/experiment/shard.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <map>
#include <set>
#include <tuple>
#include <vector>

#include "server/experiment/bundle_manifest.hpp"
#include "server/experiment/plan.hpp"

namespace hamr::server::experiment {
namespace {

using nlohmann::json;

// A plan of arms with `games` games each, seed `seed`.
Plan plan_of(const std::vector<int>& games, std::uint32_t seed = 7, int parallel = 1) {
  json arms = json::array();
  for (std::size_t a = 0; a < games.size(); ++a) {
    arms.push_back({{"name", "arm-" + std::to_string(a)},
                    {"games", games[a]},
                    {"server", {{"half_time", 5}}},
                    {"left", {{"name", "HAMR"}, {"players", 3}}},
                    {"right", {{"name", "Reactive"}, {"architecture", "reactive"},
                               {"players", 3}}}});
  }
  auto plan = parse_plan_document(
      {{"name", "small"}, {"studied", "HAMR"}, {"seed", seed}, {"parallel", parallel},
       {"arms", arms}},
      "", 0, 1);
  EXPECT_TRUE(plan) << plan.error().to_json().dump();
  return *plan;
}

using GameKey = std::tuple<int, int, std::uint32_t, rcss::Side>;

GameKey key(const GameSpec& game) {
  return {game.arm, game.game, game.seed, game.studied_side};
}

TEST(ShardTest, EveryGameIsInExactlyOneShardWithItsLocalSeedAndSide) {
  const Plan plan = plan_of({5, 3, 4});
  std::set<GameKey> local;
  for (const auto& game : plan_games(plan)) {
    local.insert(key(game));
  }
  ASSERT_EQ(local.size(), 12U);
  for (int of = 1; of <= 15; ++of) {
    std::multiset<GameKey> sharded;
    for (int shard = 0; shard < of; ++shard) {
      for (const auto& game : shard_games(plan, shard, of)) {
        sharded.insert(key(game));
      }
    }
    EXPECT_EQ(sharded.size(), 12U) << "of " << of;
    EXPECT_EQ(std::set<GameKey>(sharded.begin(), sharded.end()), local) << "of " << of;
  }
}

TEST(ShardTest, AGamesShardDependsOnlyOnItsPlaceInThePlanAndN) {
  const Plan plan = plan_of({5, 3, 4});
  const auto all = plan_games(plan);
  for (int of = 1; of <= 5; ++of) {
    for (int shard = 0; shard < of; ++shard) {
      const auto games = shard_games(plan, shard, of);
      // Game g of plan order is in shard g mod N, in plan order.
      std::vector<GameKey> expected;
      for (std::size_t g = 0; g < all.size(); ++g) {
        if (static_cast<int>(g % static_cast<std::size_t>(of)) == shard) {
          expected.push_back(key(all[g]));
        }
      }
      std::vector<GameKey> got;
      for (const auto& game : games) {
        got.push_back(key(game));
      }
      EXPECT_EQ(got, expected) << shard << " of " << of;
      // The same on any machine: how many run at once changes nothing.
      const auto again = shard_games(plan_of({5, 3, 4}, 7, 4), shard, of);
      ASSERT_EQ(again.size(), games.size());
      for (std::size_t i = 0; i < games.size(); ++i) {
        EXPECT_EQ(key(again[i]), key(games[i]));
      }
    }
  }
  // Balanced: shards differ by one game at most.
  EXPECT_EQ(shard_games(plan, 0, 5).size(), 3U);
  EXPECT_EQ(shard_games(plan, 4, 5).size(), 2U);
}

TEST(ShardTest, AShardOutsideTheRangeHasNoGames) {
  const Plan plan = plan_of({2});
  EXPECT_TRUE(shard_games(plan, 2, 2).empty());
  EXPECT_TRUE(shard_games(plan, -1, 2).empty());
  EXPECT_TRUE(shard_games(plan, 0, 0).empty());
  // More shards than games: the last shards are empty, the games still once.
  EXPECT_EQ(shard_games(plan, 1, 4).size(), 1U);
  EXPECT_TRUE(shard_games(plan, 3, 4).empty());
}

TEST(BundleManifestTest, ThePlanDigestNamesTheGamesNotTheParallelism) {
  const auto digest = plan_digest(plan_of({5, 3}));
  EXPECT_EQ(digest.rfind("sha1:", 0), 0U);
  EXPECT_EQ(digest.size(), 5U + 40U);
  EXPECT_EQ(plan_digest(plan_of({5, 3}, 7, 3)), digest);
  EXPECT_NE(plan_digest(plan_of({5, 3}, 8)), digest);
  EXPECT_NE(plan_digest(plan_of({5, 4})), digest);
  // The stored document has the same digest as the plan it came from.
  EXPECT_EQ(plan_digest(json::parse(plan_to_json(plan_of({5, 3})).dump())), digest);
}

TEST(BundleManifestTest, AManifestReadsBackAndBadOnesAreRefused) {
  BundleManifest manifest;
  manifest.plan_name = "small";
  manifest.plan_digest = "sha1:00";
  manifest.shard = 1;
  manifest.of = 3;
  manifest.games = {{0, 1}, {1, 0}};
  manifest.schema_version = 4;
  manifest.program_version = "0.1.0";
  const json document = to_json(manifest);
  auto read = parse_manifest(document);
  ASSERT_TRUE(read) << read.error();
  EXPECT_EQ(to_json(*read), document);

  const auto refused = [&](const char* field, const json& value) {
    json bad = document;
    if (value.is_null()) {
      bad.erase(field);
    } else {
      bad[field] = value;
    }
    auto parsed = parse_manifest(bad);
    return parsed ? std::string() : parsed.error();
  };
  EXPECT_EQ(refused("format", 2), "manifest: format 2 is not this manager's bundle format 1");
  EXPECT_EQ(refused("shard", 3), "manifest: shard 3 is not below of 3");
  EXPECT_EQ(refused("of", 0), "manifest: of must be in 1..64000");
  EXPECT_EQ(refused("plan_digest", nullptr), "manifest: plan_digest must be a string");
  EXPECT_EQ(refused("games", json::array({json::array({0, 1})})),
            "manifest: each game must be {arm, game}");
  EXPECT_EQ(refused("schema_version", "4"), "manifest: schema_version must be an integer");
  EXPECT_EQ(parse_manifest(json::array()).error(), "manifest: not a JSON object");
}

}  // namespace
}  // namespace hamr::server::experiment
