#include "sim/physics/simulator.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "tests/sim/physics/sim_fixture.hpp"

namespace hamr::sim::physics {
namespace {

using rcss::PlayMode;
using rcss::Side;
using testing::make_test_world;
using testing::noiseless_params;
using testing::place;
using testing::RecordingListener;

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

class SimulatorTest : public ::testing::Test {
 protected:
  explicit SimulatorTest(rcss::params::ServerParams params = noiseless_params(), int types = 1)
      : world_(make_test_world(params, types)), sim_(world_, listener_) {}

  world::World world_;
  RecordingListener listener_;
  Simulator sim_;
};

TEST_F(SimulatorTest, DashFromRestAcceleratesAndCostsStamina) {
  world::Player& p = place(world_, Side::Left, 2, {-10.0, 0.0});
  world_.play_mode = PlayMode::PlayOn;
  EXPECT_TRUE(sim_.dash(p, 100.0).was_executed());
  sim_.step();
  EXPECT_NEAR(p.pos.x(), -9.4, 1e-12);
  EXPECT_NEAR(p.vel.x(), 0.24, 1e-12);
  EXPECT_DOUBLE_EQ(p.stamina, 7945.0);
  EXPECT_DOUBLE_EQ(p.capacity, 130555.0);
  EXPECT_EQ(p.counts.dash, 1);
  EXPECT_EQ(world_.time, 1);
}

TEST_F(SimulatorTest, DashReachesTerminalSpeedOfOneMetrePerCycle) {
  world::Player& p = place(world_, Side::Left, 2, {-40.0, 0.0});
  world_.play_mode = PlayMode::PlayOn;
  double speed_before_decay = 0.0;
  for (int i = 0; i < 60; ++i) {
    sim_.dash(p, 100.0);
    sim_.step();
    speed_before_decay = p.vel.norm() / 0.4;
  }
  EXPECT_NEAR(speed_before_decay, 1.0, 1e-6);
}

TEST_F(SimulatorTest, DashBeforeKickOffCostsStaminaButDoesNotMove) {
  world::Player& p = place(world_, Side::Left, 2, {-10.0, 0.0});
  sim_.dash(p, 100.0);
  sim_.step();
  EXPECT_EQ(p.pos, Eigen::Vector2d(-10.0, 0.0));
  EXPECT_EQ(p.vel, Eigen::Vector2d::Zero());
  EXPECT_DOUBLE_EQ(p.stamina, 7945.0);
  EXPECT_EQ(world_.time, 0);
  EXPECT_EQ(world_.stoppage_time, 1);
}

TEST_F(SimulatorTest, NegativePowerIsClampedToNothingButCounted) {
  world::Player& p = place(world_, Side::Left, 2, {-10.0, 0.0});
  world_.play_mode = PlayMode::PlayOn;
  sim_.dash(p, -50.0);
  sim_.step();
  EXPECT_EQ(p.pos, Eigen::Vector2d(-10.0, 0.0));
  EXPECT_DOUBLE_EQ(p.stamina, 8000.0);
  EXPECT_EQ(p.counts.dash, 1);
}

TEST_F(SimulatorTest, BackwardDashUsesBackDashRate) {
  world::Player& p = place(world_, Side::Left, 2, {-10.0, 0.0});
  world_.play_mode = PlayMode::PlayOn;
  sim_.dash(p, 100.0, 180.0);
  sim_.step();
  EXPECT_NEAR(p.pos.x(), -10.42, 1e-12);
  EXPECT_NEAR(p.pos.y(), 0.0, 1e-12);
}

TEST_F(SimulatorTest, LeftLegOnlyDashRotatesByOneRadian) {
  world::Player& p = place(world_, Side::Left, 2, {-10.0, 0.0});
  world_.play_mode = PlayMode::PlayOn;
  sim_.dash_legs(p, LegDashCommand{100.0, 0.0}, std::nullopt);
  sim_.step();
  EXPECT_NEAR(p.body, 1.0, 1e-12);  // ≈ 57°
  EXPECT_NEAR(p.pos.x(), -9.7, 1e-12);
  EXPECT_DOUBLE_EQ(p.stamina, 7995.0);
}

TEST_F(SimulatorTest, RightLegOnlyDashDoesNotRotate) {
  world::Player& p = place(world_, Side::Left, 2, {-10.0, 0.0});
  world_.play_mode = PlayMode::PlayOn;
  sim_.dash_legs(p, std::nullopt, LegDashCommand{100.0, 0.0});
  sim_.step();
  EXPECT_DOUBLE_EQ(p.body, 0.0);
  EXPECT_NEAR(p.pos.x(), -9.7, 1e-12);
}

TEST_F(SimulatorTest, OneBodyCommandPerCycleButNeckHasItsOwnSlot) {
  world::Player& p = place(world_, Side::Left, 2, {-10.0, 0.0});
  EXPECT_TRUE(sim_.dash(p, 50.0).was_executed());
  EXPECT_FALSE(sim_.turn(p, 30.0).was_executed());
  EXPECT_FALSE(sim_.kick(p, 100.0, 0.0).was_executed());
  EXPECT_TRUE(sim_.turn_neck(p, 30.0).was_executed());
  EXPECT_FALSE(sim_.turn_neck(p, 30.0).was_executed());
  sim_.step();
  EXPECT_TRUE(sim_.turn(p, 30.0).was_executed());
  EXPECT_EQ(p.counts.turn, 1);
  EXPECT_EQ(p.counts.turn_neck, 1);
}

TEST_F(SimulatorTest, TurnIsCommittedAtTheStep) {
  world::Player& p = place(world_, Side::Left, 2, {-10.0, 0.0});
  sim_.turn(p, 90.0);
  EXPECT_DOUBLE_EQ(p.body, 0.0);
  EXPECT_NEAR(p.pending_body, kPi / 2.0, 1e-12);
  sim_.step();
  EXPECT_NEAR(p.body, kPi / 2.0, 1e-12);
}

TEST_F(SimulatorTest, TurnIsReducedByInertiaAtSpeed) {
  world::Player& p = place(world_, Side::Left, 2, {-10.0, 0.0});
  p.vel = {0.5, 0.0};
  sim_.turn(p, 90.0);
  EXPECT_NEAR(p.pending_body, (kPi / 2.0) / 3.5, 1e-12);
}

TEST_F(SimulatorTest, TurnNeckIsClampedToNinetyDegrees) {
  world::Player& p = place(world_, Side::Left, 2, {-10.0, 0.0});
  sim_.turn_neck(p, 30.0);
  EXPECT_NEAR(p.neck, 30.0 * kDeg, 1e-12);
  sim_.step();
  sim_.turn_neck(p, 100.0);
  EXPECT_NEAR(p.neck, 90.0 * kDeg, 1e-12);
}

TEST_F(SimulatorTest, KickAcceleratesKickableBallImmediately) {
  world::Player& p = place(world_, Side::Left, 2, {0.0, 0.0});
  world_.play_mode = PlayMode::PlayOn;
  world_.ball.pos = {0.5, 0.0};
  EXPECT_TRUE(sim_.kick(p, 100.0, 0.0).was_executed());
  const double eff = 2.7 * (1.0 - 0.25 * 0.115 / 0.7);
  EXPECT_NEAR(world_.ball.accel.x(), eff, 1e-12);
  EXPECT_NEAR(world_.ball.accel.y(), 0.0, 1e-12);
  EXPECT_EQ(p.counts.kick, 1);
  EXPECT_NE(p.state & world::state_bits::kKick, 0U);
  sim_.step();
  EXPECT_NEAR(world_.ball.pos.x(), 0.5 + eff, 1e-12);
  EXPECT_NEAR(world_.ball.vel.x(), eff * 0.94, 1e-12);
}

TEST_F(SimulatorTest, KickDirectionIsRelativeToTheBody) {
  world::Player& p = place(world_, Side::Left, 2, {0.0, 0.0}, kPi / 2.0);
  world_.play_mode = PlayMode::PlayOn;
  world_.ball.pos = {0.0, 0.385};
  sim_.kick(p, 50.0, -90.0);
  EXPECT_NEAR(world_.ball.accel.x(), 1.35, 1e-12);
  EXPECT_NEAR(world_.ball.accel.y(), 0.0, 1e-12);
}

TEST_F(SimulatorTest, KickOutOfReachIsAFault) {
  world::Player& p = place(world_, Side::Left, 2, {0.0, 0.0});
  world_.play_mode = PlayMode::PlayOn;
  world_.ball.pos = {1.2, 0.0};
  EXPECT_TRUE(sim_.kick(p, 100.0, 0.0).was_executed());
  EXPECT_EQ(world_.ball.accel, Eigen::Vector2d::Zero());
  EXPECT_NE(p.state & world::state_bits::kKickFault, 0U);
  EXPECT_EQ(p.counts.kick, 0);
}

TEST_F(SimulatorTest, KickHasNoEffectBeforeKickOff) {
  world::Player& p = place(world_, Side::Left, 2, {0.0, 0.0});
  world_.ball.pos = {0.5, 0.0};
  sim_.kick(p, 100.0, 0.0);
  EXPECT_EQ(world_.ball.accel, Eigen::Vector2d::Zero());
  EXPECT_NE(p.state & world::state_bits::kKickFault, 0U);
}

TEST_F(SimulatorTest, KicksInOneCycleAreLimitedByBallAccelMax) {
  world::Player& a = place(world_, Side::Left, 2, {0.0, 0.0});
  world::Player& b = place(world_, Side::Left, 3, {1.0, 0.0}, kPi);
  world_.play_mode = PlayMode::PlayOn;
  world_.ball.pos = {0.5, 0.0};
  world_.ball.vel = {0.0, 0.0};
  sim_.kick(a, 100.0, 90.0);
  sim_.kick(b, 100.0, -90.0);
  const Eigen::Vector2d accel = world_.ball.accel;
  EXPECT_NEAR(accel.y(), 2.0 * 2.7 * (1.0 - 0.25 * 0.115 / 0.7), 1e-9);
  sim_.step();
  EXPECT_NEAR(world_.ball.vel.norm(), 2.7 * 0.94, 1e-9);
}

TEST_F(SimulatorTest, TackleHitsBallAndFreezesTheTackler) {
  world::Player& p = place(world_, Side::Left, 2, {0.0, 0.0});
  world_.play_mode = PlayMode::PlayOn;
  world_.ball.pos = {0.5, 0.0};
  sim_.tackle(p, 0.0, false);
  EXPECT_NEAR(world_.ball.accel.x(), 2.7, 1e-12);
  EXPECT_EQ(p.tackle_cycles, 10);
  EXPECT_NE(p.state & world::state_bits::kTackle, 0U);
  for (int i = 0; i < 9; ++i) {
    sim_.step();
    EXPECT_FALSE(sim_.dash(p, 100.0).was_executed()) << "cycle " << i;
  }
  sim_.step();
  EXPECT_TRUE(sim_.dash(p, 100.0).was_executed());
}

TEST_F(SimulatorTest, TackleBehindAlwaysFails) {
  world::Player& p = place(world_, Side::Left, 2, {0.0, 0.0});
  world_.play_mode = PlayMode::PlayOn;
  world_.ball.pos = {-0.5, 0.0};
  sim_.tackle(p, 0.0, false);
  EXPECT_EQ(world_.ball.accel, Eigen::Vector2d::Zero());
  EXPECT_NE(p.state & world::state_bits::kTackleFault, 0U);
  EXPECT_EQ(p.tackle_cycles, 10);
  EXPECT_EQ(p.counts.tackle, 1);
}

TEST_F(SimulatorTest, CatchNeedsGoaliePlayOnAndNoBan) {
  world::Player& field = place(world_, Side::Left, 2, {-45.0, 0.0});
  world::Player& goalie = place(world_, Side::Left, 1, {-50.0, 5.0}, 0.0, true);
  world_.ball.pos = {-49.0, 5.0};
  sim_.catch_ball(goalie, 0.0);  // before kick-off
  EXPECT_NE(goalie.state & world::state_bits::kCatchFault, 0U);
  world_.play_mode = PlayMode::PlayOn;
  sim_.catch_ball(field, 0.0);
  EXPECT_NE(field.state & world::state_bits::kCatchFault, 0U);
  EXPECT_EQ(field.counts.catch_, 0);
  sim_.step();
  goalie.catch_ban_cycles = 1;
  sim_.catch_ball(goalie, 0.0);
  EXPECT_FALSE(world_.ball_holder.has_value());
}

TEST_F(SimulatorTest, CatchOutsideTheRectangleStartsTheBanWithoutEffect) {
  world::Player& goalie = place(world_, Side::Left, 1, {-50.0, 5.0}, 0.0, true);
  world_.play_mode = PlayMode::PlayOn;
  world_.ball.pos = {-48.5, 5.0};  // 1.5 m ahead, beyond l = 1.2
  sim_.catch_ball(goalie, 0.0);
  EXPECT_EQ(goalie.catch_ban_cycles, 5);
  EXPECT_FALSE(world_.ball_holder.has_value());
  EXPECT_EQ(goalie.counts.catch_, 0);
}

TEST_F(SimulatorTest, SuccessfulCatchHoldsTheBallForAFreeKick) {
  world::Player& goalie = place(world_, Side::Left, 1, {-50.0, 5.0}, 0.0, true);
  world_.play_mode = PlayMode::PlayOn;
  world_.ball.pos = {-49.0, 5.0};
  world_.ball.vel = {-1.0, 0.0};
  sim_.catch_ball(goalie, 0.0);
  EXPECT_NEAR(goalie.pos.x(), -49.385, 1e-9);
  EXPECT_EQ(world_.play_mode, PlayMode::FreeKickL);
  ASSERT_TRUE(world_.ball_holder.has_value());
  EXPECT_EQ(*world_.ball_holder, world::World::index_of(Side::Left, 1));
  ASSERT_GE(listener_.messages.size(), 2U);
  EXPECT_EQ(listener_.messages[0], "goalie_catch_ball_l");
  EXPECT_EQ(listener_.messages[1], "free_kick_l");
  sim_.step();
  EXPECT_NEAR(world_.ball.pos.x(), -49.0, 1e-9);
  EXPECT_EQ(world_.ball.vel, Eigen::Vector2d::Zero());
}

TEST_F(SimulatorTest, GoalieMayMoveTwiceWithTheCaughtBall) {
  world::Player& goalie = place(world_, Side::Left, 1, {-50.0, 5.0}, 0.0, true);
  world_.play_mode = PlayMode::PlayOn;
  world_.ball.pos = {-49.0, 5.0};
  sim_.catch_ball(goalie, 0.0);
  sim_.step();
  EXPECT_TRUE(sim_.move(goalie, -45.0, 0.0).was_executed());
  sim_.step();
  EXPECT_NEAR(world_.ball.pos.x(), -45.0 + 0.385, 1e-12);
  EXPECT_TRUE(sim_.move(goalie, -46.0, 0.0).was_executed());
  sim_.step();
  const CommandResult third = sim_.move(goalie, -47.0, 0.0);
  EXPECT_FALSE(third.was_executed());
  EXPECT_EQ(third.error, "too_many_moves");
  EXPECT_EQ(goalie.counts.move, 2);
}

TEST_F(SimulatorTest, MoveIsMirroredForTheRightTeam) {
  world::Player& l = place(world_, Side::Left, 2, {0.0, 0.0});
  world::Player& r = place(world_, Side::Right, 2, {0.0, 0.0});
  EXPECT_TRUE(sim_.move(l, -10.0, 5.0).warning.empty());
  EXPECT_TRUE(sim_.move(r, -10.0, 5.0).warning.empty());
  EXPECT_EQ(l.pos, Eigen::Vector2d(-10.0, 5.0));
  EXPECT_EQ(r.pos, Eigen::Vector2d(10.0, -5.0));
}

TEST_F(SimulatorTest, MoveIntoTheOpponentHalfWarns) {
  world::Player& l = place(world_, Side::Left, 2, {0.0, 0.0});
  const CommandResult result = sim_.move(l, -0.2, 5.0);
  EXPECT_TRUE(result.was_executed());
  EXPECT_EQ(result.warning, "moving_to_opponent_field");
  EXPECT_EQ(l.pos, Eigen::Vector2d(-0.2, 5.0));
}

TEST_F(SimulatorTest, MoveIsNotAllowedDuringPlay) {
  world::Player& l = place(world_, Side::Left, 2, {-3.0, 0.0});
  world_.play_mode = PlayMode::PlayOn;
  EXPECT_FALSE(sim_.move(l, -10.0, 5.0).was_executed());
  EXPECT_EQ(l.pos, Eigen::Vector2d(-3.0, 0.0));
  world_.play_mode = PlayMode::GoalR;
  EXPECT_TRUE(sim_.move(l, -10.0, 5.0).was_executed());
}

TEST_F(SimulatorTest, MoveOntoAnotherPlayerResolvesTheCollision) {
  place(world_, Side::Left, 3, {-10.0, 0.0});
  world::Player& l = place(world_, Side::Left, 2, {-20.0, 0.0});
  sim_.move(l, -10.0, 0.0);
  EXPECT_GE((l.pos - world_.player(Side::Left, 3).pos).norm(), 0.6);
}

TEST_F(SimulatorTest, CollisionSeparatesPlayersAndReversesVelocity) {
  world::Player& a = place(world_, Side::Left, 2, {0.0, 0.0});
  world::Player& b = place(world_, Side::Right, 2, {0.5, 0.0});
  world_.ball.pos = {20.0, 0.0};
  a.vel = {0.5, 0.0};
  b.vel = {-0.5, 0.0};
  sim_.resolve_collisions();
  EXPECT_NEAR(a.pos.x(), -0.05, 1e-6);
  EXPECT_NEAR(b.pos.x(), 0.55, 1e-6);
  EXPECT_NEAR(a.vel.x(), -0.05, 1e-12);
  EXPECT_NEAR(b.vel.x(), 0.05, 1e-12);
  EXPECT_NE(a.state & world::state_bits::kPlayerCollide, 0U);
  EXPECT_TRUE(b.collided_player);
}

TEST_F(SimulatorTest, BallCollisionOutsidePlayOnMovesOnlyThePlayer) {
  world::Player& a = place(world_, Side::Left, 2, {0.2, 0.0});
  world_.ball.pos = {0.0, 0.0};
  sim_.resolve_collisions();
  EXPECT_EQ(world_.ball.pos, Eigen::Vector2d::Zero());
  EXPECT_NEAR(a.pos.x(), 0.385, 1e-6);
  EXPECT_TRUE(a.collided_ball);
}

TEST_F(SimulatorTest, GoalPostReflectsTheBall) {
  world_.play_mode = PlayMode::PlayOn;
  world_.ball.pos = {51.5, 7.07};
  world_.ball.vel = {1.0, 0.0};
  sim_.step();
  EXPECT_LT(world_.ball.vel.x(), 0.0);
  const Eigen::Vector2d post(52.44, 7.07);
  EXPECT_GE((world_.ball.pos - post).norm(), 0.06 + 0.085);
}

TEST_F(SimulatorTest, StoppageKeepsTheClock) {
  world_.play_mode = PlayMode::OffsideL;
  world_.time = 100;
  sim_.step();
  EXPECT_EQ(world_.time, 100);
  EXPECT_EQ(world_.stoppage_time, 1);
}

TEST_F(SimulatorTest, PointtoStoresAGlobalTargetAndIsBanned) {
  world::Player& p = place(world_, Side::Left, 2, {1.0, 2.0});
  EXPECT_TRUE(sim_.pointto(p, 10.0, 90.0).was_executed());
  ASSERT_TRUE(p.arm_target.has_value());
  EXPECT_NEAR(p.arm_target->x(), 1.0, 1e-12);
  EXPECT_NEAR(p.arm_target->y(), 12.0, 1e-12);
  EXPECT_FALSE(sim_.pointto(p, 5.0, 0.0).was_executed());
  sim_.step();
  EXPECT_EQ(p.arm_movable_cycles, 4);
  EXPECT_EQ(p.arm_expires_cycles, 19);
  for (int i = 0; i < 4; ++i) sim_.step();
  EXPECT_TRUE(sim_.pointto_off(p).was_executed());
  EXPECT_FALSE(p.arm_target.has_value());
  EXPECT_EQ(p.counts.pointto, 2);
}

TEST_F(SimulatorTest, AttentiontoIgnoresSelfAndAbsentPlayers) {
  world::Player& p = place(world_, Side::Left, 2, {1.0, 2.0});
  place(world_, Side::Right, 5, {5.0, 2.0});
  EXPECT_FALSE(sim_.attentionto(p, Side::Left, 2).was_executed());
  EXPECT_FALSE(sim_.attentionto(p, Side::Left, 7).was_executed());
  EXPECT_TRUE(sim_.attentionto(p, Side::Right, 5).was_executed());
  EXPECT_EQ(p.attention_side, Side::Right);
  EXPECT_EQ(p.attention_unum, 5);
  EXPECT_TRUE(sim_.attentionto_off(p).was_executed());
  EXPECT_FALSE(p.attention_side.has_value());
  EXPECT_EQ(p.counts.attentionto, 2);
}

TEST_F(SimulatorTest, ChangeFocusIsClampedToDistanceAndViewCone) {
  world::Player& p = place(world_, Side::Left, 2, {1.0, 2.0});
  sim_.change_focus(p, 50.0, 100.0);
  EXPECT_DOUBLE_EQ(p.focus_dist, 40.0);
  EXPECT_NEAR(p.focus_dir, 45.0 * kDeg, 1e-12);
  p.synch_see = true;  // normal width: 120° cone
  sim_.change_focus(p, -60.0, 100.0);
  EXPECT_DOUBLE_EQ(p.focus_dist, 0.0);
  EXPECT_NEAR(p.focus_dir, 60.0 * kDeg, 1e-12);
  EXPECT_EQ(p.counts.change_focus, 2);
}

TEST_F(SimulatorTest, ChangeViewLowIsRefusedInSynchSee) {
  world::Player& p = place(world_, Side::Left, 2, {1.0, 2.0});
  EXPECT_TRUE(sim_.change_view(p, world::ViewWidth::Wide, world::ViewQuality::Low).was_executed());
  EXPECT_EQ(p.view_quality, world::ViewQuality::Low);
  p.synch_see = true;
  EXPECT_FALSE(
      sim_.change_view(p, world::ViewWidth::Narrow, world::ViewQuality::Low).was_executed());
  EXPECT_EQ(p.view_width, world::ViewWidth::Wide);
  EXPECT_EQ(p.counts.change_view, 1);
}

TEST_F(SimulatorTest, SayCountsForPlayerAndTeam) {
  world::Player& p = place(world_, Side::Right, 2, {1.0, 2.0});
  sim_.say(p);
  sim_.say(p);
  EXPECT_EQ(p.counts.say, 2);
  EXPECT_EQ(world_.team(Side::Right).say_count, 2);
}

TEST_F(SimulatorTest, FinishCycleClearsPerCycleBitsButKeepsTackle) {
  world::Player& p = place(world_, Side::Left, 2, {0.0, 0.0});
  world_.play_mode = PlayMode::PlayOn;
  world_.ball.pos = {0.5, 0.0};
  sim_.tackle(p, 0.0, false);
  sim_.step();
  sim_.finish_cycle();
  EXPECT_NE(p.state & world::state_bits::kTackle, 0U);
  world::Player& q = place(world_, Side::Left, 3, {-20.0, 0.0});
  world_.ball.pos = {-19.5, 0.0};
  sim_.kick(q, 10.0, 0.0);
  sim_.step();
  sim_.finish_cycle();
  EXPECT_EQ(q.state & world::state_bits::kKick, 0U);
  EXPECT_NE(q.state & world::state_bits::kEnabled, 0U);
}

TEST_F(SimulatorTest, PerCycleBitsLastUntilTheNextCyclesFirstCommand) {
  world::Player& p = place(world_, Side::Left, 2, {0.0, 0.0});
  world::Player& other = place(world_, Side::Left, 3, {-20.0, 0.0});
  world_.play_mode = PlayMode::PlayOn;
  world_.ball.pos = {0.5, 0.0};
  sim_.kick(p, 10.0, 0.0);
  sim_.step();
  EXPECT_NE(p.state & world::state_bits::kKick, 0U);  // what monitors and logs see
  sim_.turn(other, 10.0);  // the next cycle starts
  EXPECT_EQ(p.state & world::state_bits::kKick, 0U);
  world_.ball.pos = p.pos + Eigen::Vector2d(0.5, 0.0);
  sim_.kick(p, 10.0, 0.0);
  sim_.step();
  EXPECT_NE(p.state & world::state_bits::kKick, 0U);
  sim_.step();  // a cycle without commands
  EXPECT_EQ(p.state & world::state_bits::kKick, 0U);
}

class SimulatorTypesTest : public SimulatorTest {
 protected:
  SimulatorTypesTest() : SimulatorTest(noiseless_params(), 18) {}
};

TEST_F(SimulatorTypesTest, FirstKickOffAssignsTypesAndRecovers) {
  world::Player& l2 = place(world_, Side::Left, 2, {-10.0, 0.0});
  place(world_, Side::Left, 3, {-10.0, 5.0});
  place(world_, Side::Left, 1, {-50.0, 0.0}, 0.0, true);
  place(world_, Side::Right, 1, {10.0, 0.0});
  l2.stamina = 3000.0;
  sim_.kick_off();
  EXPECT_EQ(world_.play_mode, PlayMode::KickOffL);
  EXPECT_EQ(listener_.messages.back(), "kick_off_l");
  EXPECT_EQ(world_.player(Side::Left, 1).type, 0);
  EXPECT_EQ(l2.type, 1);
  EXPECT_EQ(world_.player(Side::Left, 3).type, 2);
  EXPECT_EQ(world_.player(Side::Right, 1).type, 0);
  EXPECT_EQ(listener_.type_changes, (std::vector<std::string>{"l2:1", "l3:2"}));
  EXPECT_DOUBLE_EQ(l2.stamina, 8000.0);
  EXPECT_TRUE(world_.kicked_off);
}

TEST_F(SimulatorTypesTest, KickOffOutsideAHalfStartDoesNothing) {
  world_.play_mode = PlayMode::PlayOn;
  world_.time = 17;
  sim_.kick_off();
  EXPECT_EQ(world_.play_mode, PlayMode::PlayOn);
  EXPECT_TRUE(listener_.messages.empty());
}

TEST_F(SimulatorTypesTest, SubstitutionLimits) {
  place(world_, Side::Left, 2, {-10.0, 0.0});
  place(world_, Side::Left, 3, {-10.0, 5.0});
  place(world_, Side::Left, 4, {-10.0, 9.0});
  place(world_, Side::Left, 5, {-10.0, 12.0});
  EXPECT_EQ(sim_.substitute(Side::Left, 2, 18, true).error(), "out_of_range_player_type");
  EXPECT_EQ(sim_.substitute(Side::Left, 9, 3, true).error(), "no_such_player");
  // Before the kick-off substitutions are free, but pt_max still holds.
  EXPECT_TRUE(sim_.substitute(Side::Left, 2, 12, true).has_value());
  EXPECT_EQ(sim_.substitute(Side::Left, 3, 12, true).error(), "max_of_that_type_on_field");
  EXPECT_EQ(world_.team(Side::Left).substitutions, 0);
  sim_.kick_off();
  world_.play_mode = PlayMode::PlayOn;
  EXPECT_EQ(sim_.substitute(Side::Left, 2, 7, true).error(), "cannot_sub_while_playon");
  world_.play_mode = PlayMode::KickInL;
  EXPECT_TRUE(sim_.substitute(Side::Left, 2, 7, true).has_value());
  EXPECT_EQ(world_.player(Side::Left, 2).type, 7);
  EXPECT_EQ(sim_.substitute(Side::Left, 3, 7, true).error(), "no_left_of_that_type");
  EXPECT_TRUE(sim_.substitute(Side::Left, 3, 8, true).has_value());
  EXPECT_TRUE(sim_.substitute(Side::Left, 4, 9, true).has_value());
  EXPECT_EQ(sim_.substitute(Side::Left, 5, 10, true).error(), "no_subs_left");
  EXPECT_TRUE(sim_.substitute(Side::Left, 5, 10, false).has_value());  // the trainer may
  EXPECT_EQ(world_.team(Side::Left).substitutions, 4);
}

TEST_F(SimulatorTypesTest, TypeUsedOnceCannotComeBack) {
  place(world_, Side::Left, 2, {-10.0, 0.0});
  place(world_, Side::Left, 3, {-10.0, 5.0});
  sim_.kick_off();  // l2 → type 0, l3 → type 1
  world_.play_mode = PlayMode::KickInL;
  EXPECT_EQ(sim_.substitute(Side::Left, 3, 0, true).error(), "no_left_of_that_type");
  EXPECT_TRUE(sim_.substitute(Side::Left, 3, 4, true).has_value());
  EXPECT_EQ(sim_.substitute(Side::Left, 2, 1, true).error(), "no_left_of_that_type");
}

TEST_F(SimulatorTest, MakeGoalieOnlyWithoutAnotherGoalie) {
  place(world_, Side::Left, 2, {-10.0, 0.0});
  place(world_, Side::Left, 3, {-10.0, 5.0});
  EXPECT_EQ(sim_.make_goalie(Side::Left, 9, true).error(), "no_such_player");
  EXPECT_TRUE(sim_.make_goalie(Side::Left, 2, true).has_value());
  EXPECT_TRUE(world_.player(Side::Left, 2).goalie);
  EXPECT_NE(world_.player(Side::Left, 2).state & world::state_bits::kGoalie, 0U);
  EXPECT_EQ(sim_.make_goalie(Side::Left, 3, true).error(), "goalie_already_exists");
  world_.play_mode = PlayMode::PlayOn;
  EXPECT_EQ(sim_.make_goalie(Side::Right, 3, true).error(), "cannot_change_goalie_while_playon");
}

// Two matches from the same seed and the same command script end in the
// same state, noise included.
TEST(SimulatorDeterminismTest, SameSeedSameScriptSameState) {
  const auto run = [](unsigned seed) {
    world::World w = testing::make_test_world(rcss::params::ServerParams{}, 1, seed);
    referee::NullRefereeListener listener;
    Simulator sim(w, listener);
    for (const Side side : {Side::Left, Side::Right}) {
      for (int unum = 1; unum <= 11; ++unum) {
        const double s = rcss::sign(side);
        testing::place(w, side, unum, {-s * (5.0 + 4.0 * unum), -20.0 + 4.0 * unum},
                       side == Side::Left ? 0.0 : kPi, unum == 1);
      }
    }
    sim.kick_off();
    for (int cycle = 0; cycle < 300; ++cycle) {
      for (world::Player& p : w.players) {
        const Eigen::Vector2d to_ball = w.ball.pos - p.pos;
        const double dir = std::atan2(to_ball.y(), to_ball.x()) - p.body;
        if (to_ball.norm() < 1.0) {
          sim.kick(p, 80.0, (rcss::sign(p.side) > 0 ? 0.0 : 180.0) - p.body / kDeg);
        } else if (std::fabs(std::remainder(dir, 2.0 * kPi)) > 0.3) {
          sim.turn(p, std::remainder(dir, 2.0 * kPi) / kDeg);
        } else {
          sim.dash(p, 80.0);
        }
      }
      sim.step();
      sim.finish_cycle();
    }
    return w;
  };
  const world::World a = run(5);
  const world::World b = run(5);
  const world::World c = run(6);
  EXPECT_EQ(a.ball.pos, b.ball.pos);
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.play_mode, b.play_mode);
  bool differs = a.ball.pos != c.ball.pos;
  for (std::size_t i = 0; i < a.players.size(); ++i) {
    EXPECT_EQ(a.players[i].pos, b.players[i].pos) << i;
    EXPECT_EQ(a.players[i].stamina, b.players[i].stamina) << i;
    differs = differs || a.players[i].pos != c.players[i].pos;
  }
  EXPECT_TRUE(differs) << "a different seed should give a different match";
}

}  // namespace
}  // namespace hamr::sim::physics
