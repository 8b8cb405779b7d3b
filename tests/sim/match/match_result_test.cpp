#include "sim/match/match_result.hpp"

#include <gtest/gtest.h>

namespace hamr::sim::match {
namespace {

TEST(MatchResultTest, ReadsTheWorld) {
  world::World world;
  world.teams[0].name = "Alpha";
  world.teams[0].score = 3;
  world.teams[0].say_count = 12;
  world.teams[1].name = "Beta";
  world.teams[1].score = 1;
  world.time = 6000;
  const auto result = MatchResult::from_world(world, 7);
  EXPECT_EQ(result.teams[0].name, "Alpha");
  EXPECT_EQ(result.teams[0].says, 12);
  EXPECT_EQ(result.teams[1].score, 1);
  EXPECT_EQ(result.cycles, 6000);
  EXPECT_EQ(result.score_line(), "Score: 3 - 1");
}

TEST(MatchResultTest, JsonLine) {
  MatchResult result;
  result.teams[0] = {"Alpha", 2, 0, 0, 10};
  result.teams[1] = {"Beta", 1, 4, 1, 3};
  result.cycles = 400;
  result.seed = 9;
  result.game_log = "logs/a\"b.rcg";
  EXPECT_EQ(result.to_json(),
            R"({"left":{"name":"Alpha","score":2,"penalty_scored":0,"penalty_missed":0,"says":10},)"
            R"("right":{"name":"Beta","score":1,"penalty_scored":4,"penalty_missed":1,"says":3},)"
            R"("cycles":400,"seed":9,"game_log":"logs/a\"b.rcg","text_log":""})");
}

}  // namespace
}  // namespace hamr::sim::match
