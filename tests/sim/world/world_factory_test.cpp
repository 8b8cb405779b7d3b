#include "sim/world/world_factory.hpp"

#include <gtest/gtest.h>

#include "rcss/params/player_type.hpp"

namespace hamr::sim::world {
namespace {

TEST(WorldFactoryTest, MakesAllSlotsOffPitchWithFullStamina) {
  rcss::params::ServerParams params;
  const World w = make_world(params, {}, 7);
  ASSERT_EQ(w.player_types.size(), 1U);
  EXPECT_EQ(w.play_mode, rcss::PlayMode::BeforeKickOff);
  EXPECT_EQ(w.time, 0);
  EXPECT_EQ(w.ball.pos, Eigen::Vector2d::Zero());
  const Player& l3 = w.player(rcss::Side::Left, 3);
  EXPECT_EQ(l3.side, rcss::Side::Left);
  EXPECT_EQ(l3.unum, 3);
  EXPECT_FALSE(l3.connected);
  EXPECT_EQ(l3.pos, Eigen::Vector2d(-9.0, -37.0));
  const Player& r11 = w.player(rcss::Side::Right, 11);
  EXPECT_EQ(r11.pos, Eigen::Vector2d(33.0, -37.0));
  EXPECT_DOUBLE_EQ(r11.stamina, 8000.0);
  EXPECT_DOUBLE_EQ(r11.capacity, 130600.0);
  EXPECT_DOUBLE_EQ(r11.effort, 1.0);
  EXPECT_DOUBLE_EQ(r11.recovery, 1.0);
}

TEST(WorldFactoryTest, SameSeedSameGenerator) {
  rcss::params::ServerParams params;
  World a = make_world(params, {}, 42);
  World b = make_world(params, {}, 42);
  World c = make_world(params, {}, 43);
  const auto first_a = a.rng();
  EXPECT_EQ(first_a, b.rng());
  EXPECT_NE(first_a, c.rng());
}

TEST(WorldFactoryTest, ConnectMarksGoalieAndResetsState) {
  rcss::params::ServerParams params;
  World w = make_world(params, {}, 1);
  Player& p = w.player(rcss::Side::Right, 1);
  p.stamina = 100.0;
  p.card = Card::Yellow;
  p.counts.kick = 4;
  Player& connected = connect_player(w, rcss::Side::Right, 1, true, 18);
  EXPECT_EQ(&connected, &p);
  EXPECT_TRUE(p.connected);
  EXPECT_TRUE(p.goalie);
  EXPECT_EQ(p.version, 18);
  EXPECT_DOUBLE_EQ(p.stamina, 8000.0);
  EXPECT_EQ(p.card, Card::None);
  EXPECT_EQ(p.state, state_bits::kEnabled | state_bits::kGoalie);
  EXPECT_EQ(p.counts.kick, 4);  // counters survive a reconnect
  EXPECT_EQ(p.pos, Eigen::Vector2d(3.0, -37.0));
}

TEST(WorldFactoryTest, DisconnectReleasesHeldBallAndParksPlayer) {
  rcss::params::ServerParams params;
  World w = make_world(params, {}, 1);
  Player& p = connect_player(w, rcss::Side::Left, 1, true, 19);
  p.pos = {-50.0, 0.0};
  p.vel = {0.3, 0.0};
  w.ball_holder = World::index_of(rcss::Side::Left, 1);
  disconnect_player(w, rcss::Side::Left, 1);
  EXPECT_FALSE(p.connected);
  EXPECT_FALSE(p.goalie);
  EXPECT_FALSE(w.ball_holder.has_value());
  EXPECT_EQ(p.pos, Eigen::Vector2d(-3.0, -37.0));
  EXPECT_EQ(p.vel, Eigen::Vector2d::Zero());
}

TEST(WorldFactoryTest, FullyRecoverUsesTypeEffortMax) {
  rcss::params::ServerParams params;
  rcss::params::PlayerType type = rcss::params::PlayerType::from_defaults(params);
  type.effort_max = 0.9;
  World w = make_world(params, {type}, 1);
  Player& p = connect_player(w, rcss::Side::Left, 2, false, 19);
  p.stamina = 10.0;
  p.recovery = 0.6;
  p.capacity = 5.0;
  fully_recover(w, p);
  EXPECT_DOUBLE_EQ(p.stamina, 8000.0);
  EXPECT_DOUBLE_EQ(p.recovery, 1.0);
  EXPECT_DOUBLE_EQ(p.effort, 0.9);
  EXPECT_DOUBLE_EQ(p.capacity, 130600.0);
}

}  // namespace
}  // namespace hamr::sim::world
