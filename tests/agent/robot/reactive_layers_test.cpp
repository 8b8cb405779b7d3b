// The reactive base team (thesis 5.2.3): Trilearn's KickTo at full power
// straight at the goal from anywhere, the fastest robot intercepts, the
// others keep their spots, and nobody talks.
#include "agent/robot/reactive_layers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace hamr::agent::robot {
namespace {

world::WorldState reactive_world(Eigen::Vector2d self, Eigen::Vector2d ball) {
  world::WorldState world;
  world.cycle = 50;
  world.self_unum = 7;
  world.play_mode = rcss::PlayMode::PlayOn;
  world.high_level.situation = world::PlaySituation::PlayOn;
  auto& me = world.teammates[6];
  me.position = self;
  me.stamina = world.stamina_max;
  me.seen_cycle = 50;
  world.ball.position = ball;
  world.ball.seen_cycle = 50;
  world.ball.confidence = 1.0;
  return world;
}

TEST(ReactiveLayersTest, WithTheBallItKicksAtFullPowerStraightAtTheGoalFromAnywhere) {
  rcss::params::ServerParams params;
  ReactiveLayers layers(params);
  coordinator::OutboundQueue outbound;
  for (const Eigen::Vector2d& at : {Eigen::Vector2d{-40.0, 20.0}, Eigen::Vector2d{40.0, -5.0}}) {
    auto world = reactive_world(at, at + Eigen::Vector2d{0.5, 0.0});
    world.high_level.ball_kickable = true;
    LayerContext context;
    context.outbound = &outbound;
    std::vector<LayerEvent> events;
    const auto action = layers.decide(world, context, events);
    ASSERT_TRUE(action.body);
    const auto* kick = std::get_if<rcss::commands::Kick>(&*action.body);
    ASSERT_NE(kick, nullptr);
    EXPECT_DOUBLE_EQ(kick->power, params.maxpower);
    const Eigen::Vector2d to_goal = Eigen::Vector2d{52.5, 0.0} - world.ball.position;
    EXPECT_NEAR(kick->direction, std::atan2(to_goal.y(), to_goal.x()) * 180.0 / std::numbers::pi,
                1e-9);
    EXPECT_FALSE(action.say);
  }
  EXPECT_EQ(outbound.size(), 0U);
}

TEST(ReactiveLayersTest, OnlyTheFastestChasesTheBallTheOthersKeepTheirSpot) {
  ReactiveLayers layers{rcss::params::ServerParams{}};
  coordinator::OutboundQueue outbound;
  LayerContext context;
  context.outbound = &outbound;
  std::vector<LayerEvent> events;
  // Robot 7 faces +x with the ball 3 m ahead, but 8 is faster: no dash at
  // the ball (deMeer5 leaves it to the fastest); it turns back towards its
  // spot, (-15, -7) shifted by 0.4 × the ball's x.
  auto world = reactive_world({-15.0, -7.0}, {-12.0, -7.0});
  world.high_level.fastest_teammate = 8;
  auto action = layers.decide(world, context, events);
  ASSERT_TRUE(action.body);
  EXPECT_TRUE(std::holds_alternative<rcss::commands::Turn>(*action.body));
  world.high_level.fastest_teammate = 7;
  world.high_level.self_cycles = 3;
  world.high_level.self_intercept = {-12.0, -7.0};
  action = layers.decide(world, context, events);
  ASSERT_TRUE(action.body);
  EXPECT_TRUE(std::holds_alternative<rcss::commands::Dash>(*action.body));
}

}  // namespace
}  // namespace hamr::agent::robot
