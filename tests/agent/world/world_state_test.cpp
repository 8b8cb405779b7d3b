#include "agent/world/world_state.hpp"

#include <gtest/gtest.h>

namespace hamr::agent::world {
namespace {

TEST(WorldStateTest, LooksPlayersUpByUniformNumber) {
  WorldState world;
  world.self_unum = 4;
  world.teammates[3].position = {-10.0, 2.0};
  world.teammates[3].seen_cycle = 7;
  world.opponents[10].type = 3;
  EXPECT_EQ(world.self().position, Eigen::Vector2d(-10.0, 2.0));
  EXPECT_TRUE(world.teammate(4)->known());
  EXPECT_FALSE(world.teammate(5)->known());
  EXPECT_EQ(world.opponent(11)->type, 3);
  EXPECT_EQ(world.opponent(0), std::nullopt);
  EXPECT_EQ(world.teammate(12), std::nullopt);
  EXPECT_FALSE(world.ball.known());
}

}  // namespace
}  // namespace hamr::agent::world
