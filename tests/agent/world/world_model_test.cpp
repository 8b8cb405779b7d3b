#include "agent/world/world_model.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <variant>

#include <gtest/gtest.h>

#include "rcss/geometry/angles.hpp"
#include "rcss/params/player_type.hpp"
#include "rcss/params/server_params.hpp"
#include "tests/agent/world/sim_messages.hpp"
#include "tests/sim/sensors/test_world.hpp"

namespace hamr::agent::world {
namespace {

using rcss::geometry::deg_to_rad;
using rcss::geometry::normalize_deg;
using rcss::geometry::polar;
using rcss::sensors::See;
using rcss::sensors::SeenObject;
using sim::sensors::testing::join;
using sim::sensors::testing::make_test_world;
using testing::parse;

// A robot of team `team` on `side` as number `unum`, told so by the init
// reply.
WorldModel robot(const std::string& team, rcss::Side side, int unum, bool goalie = false) {
  WorldModel model(team, goalie);
  model.update(parse(std::string("(init ") + rcss::side_char(side) + " " +
                     std::to_string(unum) + " before_kick_off)"));
  return model;
}

// Feeds sense_body then see of `player`, as the server sends them.
void sense(WorldModel& model, sim::world::World& w, const sim::world::Player& player) {
  model.update(testing::sense_body_of(w, player));
  model.update(testing::see_of(w, player));
}

SeenObject seen_player(std::string team, std::optional<int> unum, double distance,
                       double direction) {
  SeenObject object;
  object.kind = rcss::sensors::ObjectKind::Player;
  object.name = "p";
  object.team = std::move(team);
  object.unum = unum;
  object.distance = distance;
  object.direction = direction;
  return object;
}

TEST(WorldModelTest, LocalisesItselfAndReadsItsBodyFromSenseBody) {
  sim::world::World w = make_test_world(2);
  w.play_mode = rcss::PlayMode::PlayOn;
  sim::world::Player& self = join(w, rcss::Side::Left, 4, {-20.0, 15.0}, 30.0);
  self.neck = deg_to_rad(-40.0);
  self.stamina = 6000.0;
  self.effort = 0.9;
  WorldModel model = robot("TeamA", rcss::Side::Left, 4);
  sense(model, w, self);

  const WorldState s = model.state();
  EXPECT_EQ(s.self_unum, 4);
  EXPECT_EQ(s.side, rcss::Side::Left);
  EXPECT_LE((s.self().position - Eigen::Vector2d(-20.0, 15.0)).norm(), 0.5);
  EXPECT_NEAR(normalize_deg(s.self_body_deg - 30.0), 0.0, 2.0);
  EXPECT_DOUBLE_EQ(s.self_neck_deg, -40.0);
  EXPECT_DOUBLE_EQ(s.self().stamina, 6000.0);
  EXPECT_DOUBLE_EQ(s.self_effort, 0.9);
  EXPECT_DOUBLE_EQ(s.self_confidence, 1.0);
  ASSERT_TRUE(model.last_fix().has_value());
}

TEST(WorldModelTest, MirrorsEverythingIntoTheRightTeamsFrame) {
  sim::world::World w = make_test_world(3);
  sim::world::Player& self = join(w, rcss::Side::Right, 9, {10.0, 5.0}, 180.0);
  join(w, rcss::Side::Right, 7, {5.0, 0.0}, 90.0);
  join(w, rcss::Side::Left, 3, {0.0, 10.0}, 0.0);
  w.ball.pos = {6.0, 8.0};
  WorldModel model = robot("TeamB", rcss::Side::Right, 9);
  sense(model, w, self);

  const WorldState s = model.state();
  // Global (10, 5) facing 180° is (−10, −5) facing 0° in our frame.
  EXPECT_LE((s.self().position - Eigen::Vector2d(-10.0, -5.0)).norm(), 0.5);
  EXPECT_NEAR(normalize_deg(s.self_body_deg), 0.0, 2.0);
  EXPECT_LE((s.ball.position - Eigen::Vector2d(-6.0, -8.0)).norm(), 0.5);
  ASSERT_TRUE(s.teammate(7)->known());
  EXPECT_LE((s.teammate(7)->position - Eigen::Vector2d(-5.0, 0.0)).norm(), 0.5);
  ASSERT_TRUE(s.teammate(7)->body_deg.has_value());
  EXPECT_NEAR(normalize_deg(*s.teammate(7)->body_deg - 270.0), 0.0, 3.0);
  ASSERT_TRUE(s.opponent(3)->known());
  EXPECT_LE((s.opponent(3)->position - Eigen::Vector2d(0.0, -10.0)).norm(), 0.5);
  EXPECT_FALSE(s.opponent(4)->known());
}

TEST(WorldModelTest, BallVelocityFromDistanceAndDirectionChanges) {
  sim::world::World w = make_test_world(4);
  sim::world::Player& self = join(w, rcss::Side::Left, 1, {0.0, 0.0}, 0.0);
  self.vel = {0.2, 0.0};
  w.ball.pos = {3.0, 2.0};
  w.ball.vel = {-1.2, 0.6};
  WorldModel model = robot("TeamA", rcss::Side::Left, 1);
  sense(model, w, self);
  const WorldState s = model.state();
  // Both changes scale with the reported DIST (3.7 for the true 3.61, the
  // movable objects' log quantisation of ±5%): |v − v_self| = 1.52 is off by
  // up to 0.08, the 0.02 rounding of DISTCHG/DIST adds up to 0.04.
  EXPECT_LE((s.ball.velocity - Eigen::Vector2d(-1.2, 0.6)).norm(), 0.12)
      << s.ball.velocity.transpose();
  EXPECT_EQ(s.ball.seen_cycle, 0);
  EXPECT_DOUBLE_EQ(s.ball.confidence, 1.0);
}

TEST(WorldModelTest, PredictsTheBallWithTheServersBallDecay) {
  // A server_param message with ball_decay 0.5 must replace the default.
  rcss::params::ServerParams params;
  params.ball_decay = 0.5;
  WorldModel model = robot("TeamA", rcss::Side::Left, 1);
  model.update(parse(params.to_message(19)));
  EXPECT_DOUBLE_EQ(model.server_params().ball_decay, 0.5);

  sim::world::World w = make_test_world(5);
  w.params = params;
  sim::world::Player& self = join(w, rcss::Side::Left, 1, {0.0, 0.0}, 0.0);
  w.ball.pos = {5.0, 0.0};
  w.ball.vel = {1.0, 0.0};
  sense(model, w, self);
  const WorldState seen = model.state();
  for (int t = 1; t <= 3; ++t) {
    model.update(parse("(sense_body " + std::to_string(t) +
                       " (view_mode high normal) (stamina 8000 1 130600) (speed 0 0) "
                       "(head_angle 0) (kick 0) (dash 0) (turn 0) (say 0))"));
  }
  const WorldState later = model.state();
  const Eigen::Vector2d v = seen.ball.velocity;
  EXPECT_LE((later.ball.position - (seen.ball.position + v * (1.0 + 0.5 + 0.25))).norm(), 1e-9);
  EXPECT_LE((later.ball.velocity - v * 0.125).norm(), 1e-9);
  EXPECT_EQ(later.ball.seen_cycle, 0);
  EXPECT_EQ(later.cycle, 3);
}

TEST(WorldModelTest, VelocityByDifferenceWhenTheSeeCarriesNoChanges) {
  WorldModel model = robot("TeamA", rcss::Side::Left, 1);
  const std::string body =
      " (view_mode high normal) (stamina 8000 1 130600) (speed 0 0) (head_angle 0) (kick 0) "
      "(dash 0) (turn 0) (say 0))";
  // At (−10, 0) facing 0; the ball 10 m ahead, then 11.88 m two cycles later:
  // v0·(1 + 0.94) = 1.88 → v0 = 0.969…, now v0·0.94².
  model.update(parse("(sense_body 1" + body));
  model.update(parse("(see 1 ((f c) 10 0) ((l r) 62.5 90) ((b) 10 0))"));
  model.update(parse("(sense_body 2" + body));
  model.update(parse("(sense_body 3" + body));
  model.update(parse("(see 3 ((f c) 10 0) ((l r) 62.5 90) ((b) 11.9 0))"));
  const WorldState s = model.state();
  const double v0 = 1.9 / 1.94;
  EXPECT_NEAR(s.ball.velocity.x(), v0 * 0.94 * 0.94, 0.02);
  EXPECT_NEAR(s.ball.velocity.y(), 0.0, 0.02);
}

TEST(WorldModelTest, ConfidenceDecaysWithEveryUnseenStep) {
  sim::world::World w = make_test_world(6);
  sim::world::Player& self = join(w, rcss::Side::Left, 1, {0.0, 0.0}, 0.0);
  join(w, rcss::Side::Right, 5, {10.0, 2.0}, 0.0);
  w.ball.pos = {3.0, 0.0};
  WorldModel model = robot("TeamA", rcss::Side::Left, 1);
  sense(model, w, self);
  EXPECT_DOUBLE_EQ(model.state().opponent(5)->confidence, 1.0);
  // Ten steps without a see; the clock stands still (before_kick_off), the
  // world model still counts the steps.
  for (int i = 0; i < 10; ++i) {
    model.update(testing::sense_body_of(w, self));
  }
  const WorldState s = model.state();
  EXPECT_EQ(model.steps(), 11);
  EXPECT_NEAR(s.opponent(5)->confidence, std::pow(0.95, 10), 1e-12);
  EXPECT_NEAR(s.ball.confidence, std::pow(0.95, 10), 1e-12);
  EXPECT_NEAR(s.self_confidence, std::pow(0.95, 10), 1e-12);
  EXPECT_DOUBLE_EQ(s.opponent(6)->confidence, 0.0);
}

// Issue 11: the referee centres the ball for a kick-off, mostly out of
// sight (at half time, after a goal); the robots kept the old sighting.
TEST(WorldModelTest, AKickOffPutsTheBallOnTheCentreSpot) {
  for (const char* kick_off : {"kick_off_l", "kick_off_r"}) {
    WorldModel model = robot("TeamB", rcss::Side::Right, 9);
    // At (−10, 0) in our frame facing 0: the ball 5 m ahead, moving.
    model.update(parse("(see 0 ((f c) 10 0) ((l l) 62.5 90) ((b) 5 0 0.5 0))"));
    ASSERT_GT(model.state().ball.position.x(), -6.0);
    model.update(parse(std::string("(hear 0 referee ") + kick_off + ")"));
    const WorldState s = model.state();
    EXPECT_EQ(s.ball.position, Eigen::Vector2d::Zero()) << kick_off;
    EXPECT_EQ(s.ball.velocity, Eigen::Vector2d::Zero()) << kick_off;
    EXPECT_DOUBLE_EQ(s.ball.confidence, 1.0) << kick_off;
  }
}

TEST(WorldModelTest, ABallMissingFromTheViewConeIsLost) {
  WorldModel model = robot("TeamA", rcss::Side::Left, 1);
  // At (−10, 0) facing 0: the ball 5 m ahead, then a see without it.
  model.update(parse("(see 0 ((f c) 10 0) ((l r) 62.5 90) ((b) 5 0))"));
  EXPECT_DOUBLE_EQ(model.state().ball.confidence, 1.0);
  model.update(parse("(see 0 ((f c) 10 0) ((l r) 62.5 90))"));
  EXPECT_DOUBLE_EQ(model.state().ball.confidence, 0.0);
  EXPECT_EQ(model.state().ball.seen_cycle, 0);
  EXPECT_EQ(model.state().high_level.possession, Possession::Nobody);
  // Behind us it is merely out of sight: the confidence stays.
  model.update(parse("(see 0 ((f c) 10 0) ((l r) 62.5 90) ((b) 5 0))"));
  model.update(parse("(see 0 ((f c) 10 180) ((l l) 42.5 90))"));
  EXPECT_DOUBLE_EQ(model.state().ball.confidence, 1.0);
}

// The normal synch-see cone is 120 degrees wide: a ball expected 50 degrees
// off the head is inside it but within the 15 degree margin of its edge,
// where an unseen ball is more likely just outside; 40 degrees off, it is
// lost.
TEST(WorldModelTest, ABallMissingNearTheViewConesEdgeIsKept) {
  WorldModel model = robot("TeamA", rcss::Side::Left, 1);
  model.update(parse("(see 0 ((f c) 10 0) ((l r) 62.5 90) ((b) 5 50))"));
  model.update(parse("(see 0 ((f c) 10 0) ((l r) 62.5 90))"));
  EXPECT_DOUBLE_EQ(model.state().ball.confidence, 1.0);
  model.update(parse("(see 0 ((f c) 10 0) ((l r) 62.5 90) ((b) 5 40))"));
  model.update(parse("(see 0 ((f c) 10 0) ((l r) 62.5 90))"));
  EXPECT_DOUBLE_EQ(model.state().ball.confidence, 0.0);
}

TEST(WorldModelTest, MatchesPlayersSeenWithoutNumbersToTheNearestTrack) {
  WorldModel model = robot("Us", rcss::Side::Left, 2);
  // At (−10, 0) facing 0 (centre flag 10 m ahead, right line straight on).
  See see;
  see.time = 1;
  SeenObject flag;
  flag.kind = rcss::sensors::ObjectKind::Flag;
  flag.name = "f c";
  flag.distance = 10.0;
  flag.direction = 0.0;
  SeenObject line;
  line.kind = rcss::sensors::ObjectKind::Line;
  line.name = "l r";
  line.distance = 62.5;
  line.direction = 90.0;
  see.objects = {flag, line, seen_player("Them", 7, 10.0, 90.0),
                 seen_player("Us", 5, 10.0, -90.0)};
  model.update(see);
  // Next see: both without numbers, moved a little; a third opponent far away
  // matches nothing; a player of unknown team goes to the nearest track.
  see.time = 2;
  see.objects = {flag, line, seen_player("Them", std::nullopt, 10.5, 88.0),
                 seen_player("Us", std::nullopt, 9.5, -92.0),
                 seen_player("Them", std::nullopt, 40.0, 0.0)};
  model.update(see);
  const WorldState s = model.state();
  EXPECT_EQ(s.opponent(7)->seen_cycle, 2);
  EXPECT_NEAR(s.opponent(7)->position.y(), 10.5 * std::sin(deg_to_rad(88.0)), 0.2);
  EXPECT_EQ(s.teammate(5)->seen_cycle, 2);
  ASSERT_EQ(s.unknown_opponents.size(), 1U);
  EXPECT_NEAR(s.unknown_opponents[0].position.x(), 30.0, 0.2);
  EXPECT_TRUE(s.unknown_teammates.empty());

  SeenObject anonymous = seen_player("", std::nullopt, 10.0, 89.0);
  anonymous.team.reset();
  see.time = 3;
  see.objects = {flag, line, anonymous};
  model.update(see);
  EXPECT_EQ(model.state().opponent(7)->seen_cycle, 3);
  EXPECT_EQ(model.state().teammate(5)->seen_cycle, 2);
}

TEST(WorldModelTest, PredictsItsOwnMotionBetweenSees) {
  // Dashing along +x: the step moves the player by speed/decay, which the
  // sense_body tells; the model follows the sim within 0.3 m between sees.
  sim::world::World w = make_test_world(8);
  w.play_mode = rcss::PlayMode::PlayOn;
  sim::world::Player& self = join(w, rcss::Side::Left, 1, {-30.0, 5.0}, 0.0);
  WorldModel model = robot("TeamA", rcss::Side::Left, 1);
  model.update(parse("(hear 0 referee play_on)"));
  sense(model, w, self);
  const double decay = w.player_types[0].player_decay;
  const double accel = 100.0 * w.player_types[0].dash_power_rate;
  for (int t = 1; t <= 6; ++t) {
    // The model's equations without noise: v += a, p += v, v *= decay.
    self.vel += polar(accel, self.body);
    if (self.vel.norm() > w.player_types[0].player_speed_max) {
      self.vel *= w.player_types[0].player_speed_max / self.vel.norm();
    }
    self.pos += self.vel;
    self.vel *= decay;
    w.time = t;
    model.update(testing::sense_body_of(w, self));
    if (t % 3 == 0) {
      model.update(testing::see_of(w, self));
    }
    EXPECT_LE((model.state().self().position - self.pos).norm(), 0.3) << "cycle " << t;
  }
  EXPECT_LE((model.state().self_velocity - self.vel).norm(), 0.02);
}

TEST(WorldModelTest, TracksAMovingOpponentAndTheBallBetweenSees) {
  // An opponent runs flat out (1 m per step: velocity 0.4 after decay) and
  // the ball rolls; sees every other cycle (normal width in synch mode).
  // Between sees the model predicts by the movement equations (the runner
  // is assumed to stop dashing: 0.4 m instead of 1 m), so everything stays
  // within a metre of the truth; velocities within 0.15.
  sim::world::World w = make_test_world(12);
  w.play_mode = rcss::PlayMode::PlayOn;
  sim::world::Player& self = join(w, rcss::Side::Left, 2, {-15.0, 0.0}, 0.0);
  sim::world::Player& runner = join(w, rcss::Side::Right, 8, {-3.0, 4.0}, -90.0);
  w.ball.pos = {-8.0, -3.0};
  w.ball.vel = {1.5, 0.4};
  WorldModel model = robot("TeamA", rcss::Side::Left, 2);
  model.update(parse("(hear 0 referee play_on)"));
  const Eigen::Vector2d run{0.0, -0.4};
  for (int t = 0; t <= 8; ++t) {
    if (t > 0) {
      runner.pos += run / w.player_types[0].player_decay;
      w.ball.pos += w.ball.vel;
      w.ball.vel *= w.params.ball_decay;
    }
    runner.vel = run;
    w.time = t;
    model.update(testing::sense_body_of(w, self));
    if (t % 2 == 0) {
      model.update(testing::see_of(w, self));
    }
    const WorldState s = model.state();
    EXPECT_LE((s.opponent(8)->position - runner.pos).norm(), 1.0) << "cycle " << t;
    EXPECT_LE((s.ball.position - w.ball.pos).norm(), 1.0) << "cycle " << t;
  }
  const WorldState s = model.state();
  EXPECT_LE((s.opponent(8)->velocity - run).norm(), 0.15) << s.opponent(8)->velocity.transpose();
  EXPECT_LE((s.ball.velocity - w.ball.vel).norm(), 0.15);
  EXPECT_NEAR(*s.opponent(8)->body_deg, -90.0, 2.0);
  EXPECT_EQ(s.opponent(8)->seen_cycle, 8);
}

TEST(WorldModelTest, TurnsAndNeckFollowTheCommandsSent) {
  WorldModel model = robot("TeamA", rcss::Side::Left, 1);
  model.update(parse("(see 0 ((f c) 10 0) ((l r) 62.5 90))"));
  model.on_command_sent(rcss::commands::Turn{60.0});
  model.on_command_sent(rcss::commands::TurnNeck{30.0});
  // At rest the turn is the full moment; the truncated head angle 29 agrees
  // with the 30° the model computed (spec §0.2), so 30 is kept.
  model.update(parse("(sense_body 1 (view_mode high normal) (stamina 8000 1 130600) "
                     "(speed 0 0) (head_angle 29) (kick 0) (dash 0) (turn 1) (say 0))"));
  EXPECT_NEAR(model.state().self_body_deg, 60.0, 1e-9);
  EXPECT_NEAR(model.state().self_neck_deg, 30.0, 1e-9);
}

TEST(WorldModelTest, PredictsOnlyCommandsTheCountersShowExecuted) {
  WorldModel model = robot("TeamA", rcss::Side::Left, 1);
  const auto body = [](int time, int turns, int necks) {
    return parse("(sense_body " + std::to_string(time) +
                 " (view_mode high normal) (stamina 8000 1 130600) (speed 0 0) (head_angle " +
                 std::to_string(10 * necks) + ") (kick 0) (dash 2) (turn " +
                 std::to_string(turns) + ") (say 0) (turn_neck " + std::to_string(necks) +
                 ") (catch 0) (move 0) (change_view 0) (tackle (expires 3) (count 1)) "
                 "(collision (player)))");
  };
  model.update(body(0, 0, 0));
  // The turn arrived too late for step 1: the counter stays, no turn.
  model.on_command_sent(rcss::commands::Turn{60.0});
  model.update(body(1, 0, 0));
  EXPECT_NEAR(model.state().self_body_deg, 0.0, 1e-9);
  model.on_command_sent(rcss::commands::Turn{60.0});
  model.on_command_sent(rcss::commands::TurnNeck{10.0});
  model.update(body(2, 1, 1));
  const WorldState s = model.state();
  EXPECT_NEAR(s.self_body_deg, 60.0, 1e-9);
  EXPECT_NEAR(s.self_neck_deg, 10.0, 1e-9);
  EXPECT_EQ(s.counters.turn, 1);
  EXPECT_EQ(s.counters.dash, 2);
  EXPECT_EQ(s.counters.turn_neck, 1);
  EXPECT_EQ(s.counters.move, 0);
  EXPECT_EQ(s.tackle_expires, 3);
  EXPECT_TRUE(s.collided);
}

TEST(WorldModelTest, ACollisionReversesTheReportedVelocity) {
  WorldModel model = robot("TeamA", rcss::Side::Left, 1);
  model.update(parse("(hear 0 referee play_on)"));
  model.update(parse("(see 0 ((f c) 10 0) ((l r) 62.5 90))"));
  const Eigen::Vector2d start = model.state().self().position;
  // Ran 1 m forward into the ball: v = 1·0.4 after decay, then ×(−0.1).
  model.update(parse("(sense_body 1 (view_mode high normal) (stamina 8000 1 130600) "
                     "(speed 0.04 180) (head_angle 0) (kick 0) (dash 1) (turn 0) (say 0) "
                     "(collision (ball)))"));
  const WorldState s = model.state();
  EXPECT_NEAR(s.self().position.x() - start.x(), 1.0, 1e-6);
  EXPECT_NEAR(s.self_velocity.x(), -0.04, 1e-6);
}

TEST(WorldModelTest, MoveBeforeKickOffTeleportsInTheTeamFrame) {
  WorldModel model = robot("TeamB", rcss::Side::Right, 3);
  model.on_command_sent(rcss::commands::Move{-15.0, 7.0});
  model.update(parse("(sense_body 0 (view_mode high normal) (stamina 8000 1 130600) "
                     "(speed 0 0) (head_angle 0) (kick 0) (dash 0) (turn 0) (say 0))"));
  EXPECT_EQ(model.state().self().position, Eigen::Vector2d(-15.0, 7.0));
  // In play_on a move is ignored by the server, and by the model.
  model.update(parse("(hear 0 referee play_on)"));
  model.on_command_sent(rcss::commands::Move{-30.0, 0.0});
  model.update(parse("(sense_body 1 (view_mode high normal) (stamina 8000 1 130600) "
                     "(speed 0 0) (head_angle 0) (kick 0) (dash 0) (turn 0) (say 0))"));
  EXPECT_EQ(model.state().self().position, Eigen::Vector2d(-15.0, 7.0));
}

TEST(WorldModelTest, PredictsItsOwnKickWithTheKickModel) {
  WorldModel model = robot("TeamA", rcss::Side::Left, 1);
  model.update(parse("(hear 0 referee play_on)"));
  // At (−10, 0) facing 0, ball 0.6 m straight ahead and still.
  model.update(parse("(see 0 ((f c) 10 0) ((l r) 62.5 90) ((b) 0.6 0 0 0))"));
  const WorldState before = model.state();
  model.on_command_sent(rcss::commands::Kick{100.0, 0.0});
  model.update(parse("(sense_body 1 (view_mode high normal) (stamina 8000 1 130600) "
                     "(speed 0 0) (head_angle 0) (kick 1) (dash 0) (turn 0) (say 0))"));
  const WorldState after = model.state();
  // eff = 100·0.027·(1 − 0 − 0.25·(d − 0.385)/0.7), d the seen distance.
  const double d = (before.ball.position - before.self().position).norm();
  const double eff = 2.7 * (1.0 - 0.25 * (d - 0.385) / 0.7);
  EXPECT_NEAR(after.ball.position.x() - before.ball.position.x(), eff, 1e-6);
  EXPECT_NEAR(after.ball.velocity.x(), eff * 0.94, 1e-6);
}

TEST(WorldModelTest, KeepsReceivedInformationOnlyIfNewer) {
  sim::world::World w = make_test_world(9);
  sim::world::Player& self = join(w, rcss::Side::Left, 1, {0.0, 0.0}, 0.0);
  w.ball.pos = {5.0, 0.0};
  join(w, rcss::Side::Right, 2, {8.0, 1.0}, 0.0);
  w.time = 20;
  WorldModel model = robot("TeamA", rcss::Side::Left, 1);
  sense(model, w, self);
  EXPECT_FALSE(model.receive_ball(19, {30.0, 0.0}, {0.0, 0.0}));
  EXPECT_FALSE(model.receive_ball(20, {30.0, 0.0}, {0.0, 0.0}));
  EXPECT_FALSE(model.receive_player(false, 2, 20, {40.0, 0.0}));
  EXPECT_FALSE(model.receive_player(true, 1, 21, {40.0, 0.0}));  // ourselves
  EXPECT_FALSE(model.receive_player(false, 12, 21, {40.0, 0.0}));
  EXPECT_LE((model.state().ball.position - Eigen::Vector2d(5.0, 0.0)).norm(), 0.5);

  // Two cycles later a team-mate tells us what it saw one cycle ago.
  for (int t = 21; t <= 22; ++t) {
    w.time = t;
    model.update(testing::sense_body_of(w, self));
  }
  EXPECT_TRUE(model.receive_ball(21, {30.0, 0.0}, {1.0, 0.0}));
  EXPECT_TRUE(model.receive_player(true, 6, 21, {-5.0, 3.0}));
  EXPECT_TRUE(model.receive_player(false, 2, 21, {9.0, 1.0}));
  const WorldState s = model.state();
  EXPECT_EQ(s.ball.seen_cycle, 21);
  EXPECT_LE((s.ball.position - Eigen::Vector2d(31.0, 0.0)).norm(), 1e-9);
  EXPECT_NEAR(s.ball.confidence, 0.95, 1e-12);
  EXPECT_EQ(s.teammate(6)->position, Eigen::Vector2d(-5.0, 3.0));
  EXPECT_EQ(s.opponent(2)->seen_cycle, 21);
}

TEST(WorldModelTest, RefereeMessagesSetPlayModeAndScore) {
  WorldModel model = robot("TeamB", rcss::Side::Right, 5);
  model.update(parse("(hear 0 referee kick_off_l)"));
  EXPECT_EQ(model.play_mode(), rcss::PlayMode::KickOffL);
  EXPECT_EQ(model.state().high_level.situation, PlaySituation::KickOffThem);
  model.update(parse("(hear 310 referee goal_r_1)"));
  EXPECT_EQ(model.play_mode(), rcss::PlayMode::GoalR);
  EXPECT_EQ(model.state().our_score, 1);
  EXPECT_EQ(model.state().high_level.situation, PlaySituation::GoalUs);
  model.update(parse("(hear 400 referee offside_r)"));
  EXPECT_EQ(model.state().high_level.situation, PlaySituation::FreeKickThem);
  // Other players' says and unknown referee words leave the mode alone.
  model.update(parse("(hear 401 30 our 4 \"play_on\")"));
  model.update(parse("(hear 401 referee yellow_card_l_4)"));
  model.update(parse("(hear 401 referee goal_l_x)"));
  EXPECT_EQ(model.play_mode(), rcss::PlayMode::OffsideR);
  model.update(parse("(score 402 1 3)"));
  EXPECT_EQ(model.state().their_score, 3);
}

// sense_body at `time` with the kick and dash counters, nothing else moving.
rcss::sensors::ServerMessage counters_body(int time, int kicks, int dashes) {
  return parse("(sense_body " + std::to_string(time) +
               " (view_mode high normal) (stamina 8000 1 130600) (speed 0 0) (head_angle 0) "
               "(kick " + std::to_string(kicks) + ") (dash " + std::to_string(dashes) +
               ") (turn 0) (say 0))");
}

// rcssserver's FreeKickRef: the taker of a set play may kick again without
// dashing (a compound kick); once it has dashed, touching the ball before
// another player has is a free-kick fault.
TEST(WorldModelTest, OurSetPlaysTakerMayTouchTheBallAgainOnlyUntilItDashes) {
  WorldModel model = robot("TeamA", rcss::Side::Left, 6);
  model.update(parse("(hear 0 referee free_kick_l)"));
  model.update(counters_body(0, 0, 0));
  // At (−10, 0) facing 0, the ball 0.6 m ahead.
  model.update(parse("(see 0 ((f c) 10 0) ((l r) 62.5 90) ((b) 0.6 0 0 0))"));
  EXPECT_EQ(model.state().set_play_taker, 0);
  model.on_command_sent(rcss::commands::Kick{30.0, 0.0});
  model.update(parse("(hear 0 referee play_on)"));
  model.update(counters_body(1, 1, 0));
  WorldState s = model.state();
  EXPECT_EQ(s.set_play_taker, 6);
  EXPECT_TRUE(s.self_may_touch_ball);
  EXPECT_EQ(s.high_level.fastest_teammate, 0);
  model.update(counters_body(2, 1, 1));
  EXPECT_FALSE(model.state().self_may_touch_ball);
  // Team-mate 9 on the ball, 5 m ahead: the taker is free again.
  model.update(parse("(see 2 ((f c) 10 0) ((l r) 62.5 90) ((b) 5 0 0 0) ((p \"TeamA\" 9) 5.3 0))"));
  model.update(counters_body(3, 1, 2));
  s = model.state();
  EXPECT_EQ(s.set_play_taker, 0);
  EXPECT_TRUE(s.self_may_touch_ball);
}

// The team-mates name the taker too (the one nearest the ball when the set
// play turns into play on), so that another of them goes for the ball.
TEST(WorldModelTest, TeamMatesKnowWhoTookOurSetPlay) {
  WorldModel model = robot("TeamA", rcss::Side::Left, 9);
  model.update(parse("(hear 0 referee kick_in_l)"));
  model.update(counters_body(0, 0, 0));
  model.update(parse("(see 0 ((f c) 10 0) ((l r) 62.5 90) ((b) 8 20) ((p \"TeamA\" 6) 8.5 20) "
                     "((p \"TeamA\" 7) 20 -30))"));
  model.update(parse("(hear 0 referee play_on)"));
  EXPECT_EQ(model.state().set_play_taker, 6);
  EXPECT_TRUE(model.state().self_may_touch_ball);
  // A new stoppage ends it.
  model.update(parse("(hear 0 referee offside_r)"));
  EXPECT_EQ(model.state().set_play_taker, 0);
}

// rcssserver's CatchRef: a goalie catching a ball a team-mate kicked last,
// with no opponent's kick since, commits a back pass. Other players' kicks
// and tackles are the see's `k` and new `t` flags near the ball.
TEST(WorldModelTest, ATeamMatesKickMakesTheGoaliesCatchABackPass) {
  WorldModel model = robot("TeamA", rcss::Side::Left, 1, true);
  model.update(parse("(hear 0 referee play_on)"));
  const auto step = [&](int time, int kicks, const std::string& seen) {
    model.update(counters_body(time, kicks, 0));
    model.update(parse("(see " + std::to_string(time) + " ((f c) 10 0) ((l r) 62.5 90) " + seen +
                       ")"));
  };
  // Team-mate 4 beside the ball without kicking it: nothing.
  step(0, 0, "((b) 8 10 0 0) ((p \"TeamA\" 4) 8.6 10 0 0 0 0)");
  step(1, 0, "((b) 8 10 0 0) ((p \"TeamA\" 4) 8.6 10 0 0 0 0)");
  EXPECT_FALSE(model.state().catch_is_back_pass);
  // He kicked it: a back pass from the next step on.
  step(2, 0, "((b) 7 10 -1 0) ((p \"TeamA\" 4) 8.6 10 0 0 0 0 k)");
  step(3, 0, "((b) 6 10 -1 0)");
  EXPECT_TRUE(model.state().catch_is_back_pass);
  // An opponent's tackle since (a new `t`): no back pass.
  step(4, 0, "((b) 5 10 -1 0) ((p \"TeamB\" 7) 6.5 10 0 0 0 0 t)");
  step(5, 0, "((b) 5 12 0 0) ((p \"TeamB\" 7) 6.5 10 0 0 0 0 t)");
  EXPECT_FALSE(model.state().catch_is_back_pass);
  // Our goalie's own kick after an opponent's is not one; after a
  // team-mate's it is.
  model.on_command_sent(rcss::commands::Kick{30.0, 0.0});
  step(6, 1, "((b) 3 0 0 0) ((p \"TeamA\" 4) 3.4 0 0 0 0 0 k)");
  EXPECT_FALSE(model.state().catch_is_back_pass);
  step(7, 1, "((b) 3 0 0 0)");
  EXPECT_TRUE(model.state().catch_is_back_pass);
  model.on_command_sent(rcss::commands::Kick{30.0, 0.0});
  model.update(counters_body(8, 2, 0));
  EXPECT_TRUE(model.state().catch_is_back_pass);
}

TEST(WorldModelTest, PlayerTypesFromTheServerSetKickableAreaAndTeammateTypes) {
  WorldModel model = robot("TeamA", rcss::Side::Left, 2);
  rcss::params::PlayerType wide = rcss::params::PlayerType::from_defaults({});
  wide.id = 3;
  wide.kickable_margin = 0.9;
  model.update(parse(wide.to_message(19)));
  EXPECT_DOUBLE_EQ(model.state().kickable_area, 1.085);
  model.update(parse("(change_player_type 2 3)"));
  model.update(parse("(change_player_type 7 3)"));
  model.update(parse("(change_player_type 4)"));
  const WorldState s = model.state();
  EXPECT_NEAR(s.kickable_area, 0.3 + 0.085 + 0.9, 1e-12);
  EXPECT_EQ(s.self().type, 3);
  EXPECT_EQ(s.teammate(7)->type, 3);
  EXPECT_EQ(s.opponent(4)->type, 0);
}

TEST(WorldModelTest, BadInputNeverCrashes) {
  WorldModel model = robot("TeamA", rcss::Side::Left, 1);
  model.update(parse("(see 0 ((f c) 10 0) ((l r) 62.5 90))"));
  const Eigen::Vector2d fixed = model.state().self().position;
  // A see without landmarks, with only lines, with absurd numbers, with
  // close objects only: the pose is kept.
  for (const char* text :
       {"(see 1)", "(see 1 ((l b) 10 -30))", "(see 1 ((f c) 1e300 0) ((f l t) 1e300 10))",
        "(see 1 ((F) 1 179) ((B) 0.5 -170) ((P) 1 1))", "(see 1 ((b) 0 0) ((p) 0 0))",
        "(see 1 ((p \"TeamA\" 1) 3 3 0 0 0 0))", "(see 1 ((p \"TeamA\" 99) 3 3))"}) {
    model.update(parse(text));
    EXPECT_LE((model.state().self().position - fixed).norm(), 1e-9) << text;
  }
  // Garbage is already rejected by the parser; malformed parameter messages
  // and unknown type ids are ignored.
  EXPECT_FALSE(rcss::sensors::parse_server_message("(see 1 ((f c) x 0)").has_value());
  model.update(parse("(server_param (ball_decay abc))"));
  EXPECT_DOUBLE_EQ(model.server_params().ball_decay, 0.94);
  model.update(parse("(change_player_type 0 3)"));
  model.update(parse("(change_player_type 3 999999)"));
  EXPECT_DOUBLE_EQ(model.state().kickable_area, 1.085);
  model.update(parse("(think)"));
  model.update(parse("(error unknown_command)"));
}

bool finite_state(const WorldState& s) {
  bool ok = s.ball.position.allFinite() && s.ball.velocity.allFinite() &&
            std::isfinite(s.self_body_deg) && std::isfinite(s.self_neck_deg) &&
            s.self_velocity.allFinite() && s.ball.confidence >= 0.0 && s.ball.confidence <= 1.0;
  for (const auto* team : {&s.teammates, &s.opponents}) {
    for (const PlayerEstimate& p : *team) {
      ok = ok && p.position.allFinite() && p.velocity.allFinite() &&
           (!p.body_deg || std::isfinite(*p.body_deg)) && p.confidence >= 0.0 &&
           p.confidence <= 1.0;
    }
  }
  return ok && std::isfinite(s.high_level.offside_line) &&
         std::isfinite(s.high_level.defense_line) && s.high_level.self_intercept.allFinite();
}

TEST(WorldModelTest, RandomParsedInputKeepsTheStateFinite) {
  // Whatever the parser lets through — odd names, zero, negative, huge,
  // infinite or NaN numbers — the model never crashes and never exports a
  // non-finite number.
  std::mt19937 rng(99);
  const std::array<double, 8> special{0.0, -1.0, 1e300, -1e300,
                                      std::numeric_limits<double>::infinity(),
                                      std::numeric_limits<double>::quiet_NaN(), 0.5, 180.0};
  const std::array<const char*, 8> names{"f c", "g r", "f r t 30", "l t", "b", "p", "F", "junk"};
  const auto number = [&]() -> double {
    if (rng() % 3 == 0) {
      return special[rng() % special.size()];
    }
    return std::uniform_real_distribution<double>(-200.0, 200.0)(rng);
  };
  const auto maybe = [&]() -> std::optional<double> {
    return rng() % 2 == 0 ? std::optional<double>(number()) : std::nullopt;
  };
  WorldModel model = robot("TeamA", rcss::Side::Right, 3);
  for (int i = 0; i < 3000; ++i) {
    switch (rng() % 4) {
      case 0: {
        See see;
        see.time = static_cast<int>(rng() % 100);
        const auto count = rng() % 12;
        for (unsigned j = 0; j < count; ++j) {
          SeenObject o;
          const char* name = names[rng() % names.size()];
          o.name = name;
          o.kind = o.name == "b"   ? rcss::sensors::ObjectKind::Ball
                   : o.name == "p" ? rcss::sensors::ObjectKind::Player
                   : o.name == "l t" ? rcss::sensors::ObjectKind::Line
                                     : rcss::sensors::ObjectKind::Flag;
          if (o.kind == rcss::sensors::ObjectKind::Player && rng() % 2 == 0) {
            o.team = rng() % 2 == 0 ? "TeamA" : "TeamB";
            if (rng() % 2 == 0) {
              o.unum = static_cast<int>(rng() % 14) - 1;
            }
          }
          o.distance = maybe();
          o.direction = maybe();
          o.dist_change = maybe();
          o.dir_change = maybe();
          o.body_direction = maybe();
          see.objects.push_back(o);
        }
        model.update(see);
        break;
      }
      case 1: {
        rcss::sensors::SenseBody body;
        body.time = static_cast<int>(rng() % 100);
        body.speed = number();
        body.speed_direction = maybe();
        body.head_angle = maybe();
        body.stamina = number();
        body.effort = number();
        body.stamina_capacity = maybe();
        model.update(body);
        break;
      }
      case 2:
        model.on_command_sent(rcss::commands::Turn{number()});
        model.on_command_sent(rcss::commands::Kick{number(), number()});
        model.on_command_sent(rcss::commands::TurnNeck{number()});
        model.on_command_sent(rcss::commands::Move{number(), number()});
        break;
      default:
        model.receive_ball(static_cast<int>(rng() % 100), {number(), number()},
                           {number(), number()});
        model.receive_player(rng() % 2 == 0, static_cast<int>(rng() % 13),
                             static_cast<int>(rng() % 100), {number(), number()});
        break;
    }
    ASSERT_TRUE(finite_state(model.state())) << "step " << i;
  }
}

}  // namespace
}  // namespace hamr::agent::world
