#include "agent/controller/behaviors/defend_goal_line.hpp"
#include "agent/controller/behaviors/search_ball.hpp"
#include "agent/deliberator/deliberator.hpp"

#include <gtest/gtest.h>

#include "rcss/geometry/angles.hpp"
#include "sim/physics/simulator.hpp"
#include "tests/agent/sequencer/sim_loop.hpp"
#include "tests/sim/physics/sim_fixture.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <utility>
#include <variant>
#include <vector>

// The goalie against shots from 12 m on hamr-sim's simulation core without
// noise: it stands where DefendGoalLine puts it, the shot is kicked (the
// goalie learns of it a cycle later, as in a game), and from then on the
// goalie runs the Deliberator's open-play behaviors. Which shots it
// catches is checked against an expectation worked out here from the
// server's model alone (ball decay, the dash rates, the catch reach), not
// from the behaviors' own code.

namespace hamr::agent::sequencer {
namespace {

namespace beh = controller::behaviors;
namespace geo = rcss::geometry;
using sim::testing::make_test_world;
using sim::testing::noiseless_params;
using sim::testing::place;
using sim::testing::RecordingListener;
using testing::execute;
using testing::model_for;
using testing::true_state;

struct Shot {
  Eigen::Vector2d from;
  Eigen::Vector2d target;
  double speed;
};

// The dash rate of rcssserver's player.cpp for a dash `off_deg` off the
// body: 1 ahead, side_dash_rate square, back_dash_rate behind.
double dash_rate(const rcss::params::ServerParams& sp, double off_deg) {
  const double off = std::fabs(off_deg);
  return off > 90.0 ? sp.back_dash_rate - (sp.back_dash_rate - sp.side_dash_rate) * (180.0 - off) / 90.0
                    : sp.side_dash_rate + (1.0 - sp.side_dash_rate) * (90.0 - off) / 90.0;
}

// How far `dashes` full dashes from rest at `rate` carry a default player.
double run(const rcss::params::ServerParams& sp, const rcss::params::PlayerType& type, double rate,
           int dashes) {
  double speed = 0.0;
  double distance = 0.0;
  for (int i = 0; i < dashes; ++i) {
    speed = std::min(speed + sp.max_dash_power * type.dash_power_rate * rate, type.player_speed_max);
    distance += speed;
    speed *= type.player_decay;
  }
  return distance;
}

// The expectation: the largest margin by which the ball, at some cycle n
// before it crosses the goal line, lies inside the catch reach
// √(l² + (w/2)²) of where n − 1 dashes straight at it (it sees the kick a
// cycle late) can take a goalie at `goalie` facing `body_deg`, a catch
// turning at most max_catch_angle off the body (negative: out of reach by
// that much).
double catch_margin(const rcss::params::ServerParams& sp, const rcss::params::PlayerType& type,
                    const Shot& shot, const Eigen::Vector2d& goalie, double body_deg) {
  const double reach = std::hypot(sp.catchable_area_l, sp.catchable_area_w / 2.0);
  const Eigen::Vector2d direction = (shot.target - shot.from).normalized();
  Eigen::Vector2d ball = shot.from;
  double speed = shot.speed;
  double best = -1e9;
  for (int n = 1; n <= 30; ++n) {
    ball += direction * speed;
    speed *= sp.ball_decay;
    if (ball.x() < -52.5) {
      break;
    }
    const Eigen::Vector2d to_ball = ball - goalie;
    const double off = geo::normalize_deg(geo::rad_to_deg(geo::angle_of(to_ball)) - body_deg);
    // What is left after running straight at it lies in the same direction
    // off the body; a catch turns at most max_catch_angle off the body, so
    // a ball further round must lie in the rectangle turned that far.
    const double left = std::max(0.0, to_ball.norm() - run(sp, type, dash_rate(sp, off), n - 1));
    const double beyond = geo::deg_to_rad(std::max(0.0, std::fabs(off) - sp.max_catch_angle));
    const double margin =
        beyond > 0.0 ? std::min(sp.catchable_area_l - left * std::cos(beyond),
                                sp.catchable_area_w / 2.0 - left * std::sin(beyond))
                     : reach - left;
    best = std::max(best, margin);
  }
  return best;
}

// Plays `shot` against a goalie placed at `goalie` facing `body_deg`;
// true when it catches the ball.
bool caught(const Shot& shot, const Eigen::Vector2d& goalie, double body_deg) {
  auto world = make_test_world(noiseless_params());
  RecordingListener listener;
  sim::physics::Simulator sim(world, listener);
  auto& keeper = place(world, rcss::Side::Left, 1, goalie, geo::deg_to_rad(body_deg), true);
  world.play_mode = rcss::PlayMode::PlayOn;
  world.ball.pos = shot.from;
  world.ball.vel = (shot.target - shot.from).normalized() * shot.speed;
  deliberator::Deliberator deliberator(model_for(world));
  // The kick's cycle: the goalie, at its spot, learns of the shot next cycle.
  sim.step();
  for (int cycle = 1; cycle < 40; ++cycle) {
    if (world.ball_holder.has_value()) {
      return true;
    }
    if (world.play_mode != rcss::PlayMode::PlayOn) {
      return false;
    }
    execute(sim, keeper, deliberator.step(true_state(world, keeper)).vote);
    sim.step();
  }
  return world.ball_holder.has_value();
}

// Where DefendGoalLine puts the goalie against a ball at `ball` (no one
// else known), and its stance there (degrees).
std::pair<Eigen::Vector2d, double> spot_and_stance(const beh::DefendGoalLine& defend,
                                                   const Eigen::Vector2d& ball) {
  controller::State state;
  state.self_unum = 1;
  state.self_goalie = true;
  state.teammates[0].seen_cycle = 0;
  state.ball.position = ball;
  state.ball.seen_cycle = 0;
  const Eigen::Vector2d spot = defend.spot(state);
  state.teammates[0].position = spot;
  return {spot, defend.stance_deg(state)};
}

// Nine shots at each of two speeds across the goal mouth (0.6 m inside the
// posts) from `from`.
std::vector<Shot> shots_from(const Eigen::Vector2d& from) {
  std::vector<Shot> shots;
  for (const double speed : {3.0, 2.5}) {
    for (int i = 0; i < 9; ++i) {
      shots.push_back({from, {-52.5, -6.41 + 12.82 * i / 8.0}, speed});
    }
  }
  return shots;
}

// A noiseless hamr-sim world with its simulator, and the goalie's model
// and DefendGoalLine, for the tests that play a few cycles.
class GoalieSimTest : public ::testing::Test {
 protected:
  sim::world::World world = make_test_world(noiseless_params());
  RecordingListener listener;
  sim::physics::Simulator sim{world, listener};
  beh::BodyModel model = model_for(world);
  beh::DefendGoalLine defend{"defend_goal_line", model};
};

TEST_F(GoalieSimTest, FromItsSpotTheGoalieCatchesTheShotsTheModelSaysItReaches) {
  const auto& params = world.params;
  const auto& type = world.player_types.front();
  // 12 m out, straight in front and 40° off the centre line.
  const std::vector<Eigen::Vector2d> origins = {
      {-40.5, 0.0}, {-52.5 + 12.0 * std::cos(geo::deg_to_rad(40.0)), 12.0 * std::sin(geo::deg_to_rad(40.0))}};
  for (const Eigen::Vector2d& from : origins) {
    const auto [spot, body] = spot_and_stance(defend, from);
    // The old rule's spot, on the line to the goal centre, 25% of 12 m out.
    const Eigen::Vector2d centre_line = Eigen::Vector2d(-52.5, 0) + 3.0 * (from - Eigen::Vector2d(-52.5, 0)).normalized();
    double worst_spot = 1e9;
    double worst_centre_line = 1e9;
    int expected_sure = 0;
    int borderline = 0;
    int in_reach_centre_line = 0;
    int catches = 0;
    for (const Shot& shot : shots_from(from)) {
      const double margin = catch_margin(params, type, shot, spot, body);
      const bool sure = margin >= 0.15;
      const bool out = margin <= -0.15;
      expected_sure += sure ? 1 : 0;
      borderline += !sure && !out ? 1 : 0;
      const double centre_margin = catch_margin(params, type, shot, centre_line, body);
      in_reach_centre_line += centre_margin >= 0.0 ? 1 : 0;
      worst_spot = std::min(worst_spot, margin);
      worst_centre_line = std::min(worst_centre_line, centre_margin);
      const bool got = caught(shot, spot, body);
      catches += got ? 1 : 0;
      if (sure) {
        EXPECT_TRUE(got) << "shot from (" << from.transpose() << ") to y = " << shot.target.y()
                         << " at " << shot.speed << ", margin " << margin;
      }
      if (out) {
        EXPECT_FALSE(got) << "shot to y = " << shot.target.y() << " at " << shot.speed;
      }
    }
    // What the spot is worth against a shooter who picks the open shot: its
    // worst shot is no more out of reach (within 0.05 m) than the old rule's
    // on the line to the goal centre; and some shots are in reach.
    EXPECT_GE(worst_spot, worst_centre_line - 0.05);
    EXPECT_GT(expected_sure, 0);
    EXPECT_GE(catches, expected_sure);
    EXPECT_LE(catches, expected_sure + borderline);
    std::cout << "from (" << from.transpose() << "): spot (" << spot.transpose() << "), caught "
              << catches << " of 18, model: " << expected_sure << " sure + " << borderline
              << " borderline, worst margin " << worst_spot << "; on the centre line "
              << in_reach_centre_line << " in reach, worst " << worst_centre_line << "\n";
  }
}

// A ball dribbled across the box 15 m out, as HELIOS base's forwards do
// before they shoot (from one of their goals on hamr-sim: 11 m across in 10
// cycles): the goalie's spot moves along the goal with it, and the goalie
// must keep up. It used to run at the ball (intercepting in the box as the
// fastest team-mate, though the dribbler played it first) and was 2.8 m
// off its spot when the shot came (the shot passed 1.8 m from it); here
// 2.3 m.
TEST_F(GoalieSimTest, KeepsUpWithABallDribbledAcrossTheBox) {
  const Eigen::Vector2d start(-34.0, -16.0);
  const Eigen::Vector2d end(-38.0, -5.0);
  constexpr int kCycles = 10;
  const auto [first_spot, stance] = spot_and_stance(defend, start);
  auto& keeper = place(world, rcss::Side::Left, 1, first_spot, geo::deg_to_rad(stance), true);
  auto& dribbler = place(world, rcss::Side::Right, 9, start + Eigen::Vector2d(0.5, 0.0), geo::kPi, false);
  world.play_mode = rcss::PlayMode::PlayOn;
  deliberator::Deliberator deliberator(model);
  double worst = 0.0;
  double last = 0.0;
  for (int cycle = 1; cycle <= kCycles; ++cycle) {
    // The dribbler's touch: the ball where it is this cycle, at rest.
    world.ball.pos = start + (end - start) * cycle / kCycles;
    world.ball.vel = Eigen::Vector2d::Zero();
    dribbler.pos = world.ball.pos + Eigen::Vector2d(0.5, 0.0);
    dribbler.vel = Eigen::Vector2d::Zero();
    controller::State state = true_state(world, keeper);
    // What the high-level model says: the dribbler has it, the goalie is
    // its team's fastest and would need its run to get there.
    state.high_level.opponent_cycles = 0;
    state.high_level.self_cycles = model.cycles_to_reach(state, world.ball.pos, model.control_radius());
    execute(sim, keeper, deliberator.step(state).vote);
    sim.step();
    const controller::State after = true_state(world, keeper);
    last = (defend.spot(after) - keeper.pos).norm();
    worst = std::max(worst, last);
  }
  std::cout << "spot from (" << first_spot.transpose() << ") to ("
            << defend.spot(true_state(world, keeper)).transpose() << "): the goalie " << last
            << " m off it at the end, at worst " << worst << " m\n";
  EXPECT_LE(last, 1.0);
}

// The goalie turns to its side-on stance (here 90° round) with the ball
// 14 m out: the head turns with the body, so a neck aimed against the body
// as it was would look 90° beside the ball; it stays on the ball.
TEST_F(GoalieSimTest, TheHeadStaysOnTheBallWhileTheBodyTurns) {
  const Eigen::Vector2d ball(-40.0, 6.0);
  const auto [spot, stance] = spot_and_stance(defend, ball);
  auto& keeper = place(world, rcss::Side::Left, 1, spot, geo::deg_to_rad(stance + 90.0), true);
  world.ball.pos = ball;
  world.play_mode = rcss::PlayMode::PlayOn;
  deliberator::Deliberator deliberator(model);
  const auto step = deliberator.step(true_state(world, keeper));
  ASSERT_TRUE(step.vote.action.body && std::holds_alternative<rcss::commands::Turn>(*step.vote.action.body))
      << "the goalie turns to its stance";
  execute(sim, keeper, step.vote);
  sim.step();
  const double to_ball = geo::rad_to_deg(geo::angle_of(ball - keeper.pos));
  const double gaze = geo::rad_to_deg(keeper.body + keeper.neck);
  EXPECT_LE(std::fabs(geo::normalize_deg(gaze - to_ball)), 2.0)
      << "body " << geo::rad_to_deg(keeper.body) << ", neck " << geo::rad_to_deg(keeper.neck);
}

// A goalie that lost the ball turns to find it: the view must sweep with
// the body. A neck kept on where the ball was last seen held the view on
// one direction while the body spun, for as long as the neck's limits
// allowed (two cycles of four here; against HELIOS base on hamr-sim the
// goalie spun about 450 cycles a game, in 50 spells of 4 to 86 turns).
TEST_F(GoalieSimTest, TheViewSweepsWhileSearchingForTheBall) {
  auto& keeper = place(world, rcss::Side::Left, 1, {-47.0, 0.0}, 0.0, true);
  world.time = 100;
  world.ball.pos = {-35.0, 10.0};
  world.play_mode = rcss::PlayMode::PlayOn;
  deliberator::Deliberator deliberator(model);
  const double sweep = beh::SearchBall("search_ball", model).sweep_step_deg();
  std::vector<double> gazes;
  for (int cycle = 0; cycle < 4; ++cycle) {
    controller::State state = true_state(world, keeper);
    // Last seen 10 cycles ago, where it is now: stale.
    state.ball.seen_cycle = state.cycle - 10;
    execute(sim, keeper, deliberator.step(state).vote);
    sim.step();
    gazes.push_back(geo::rad_to_deg(keeper.body + keeper.neck));
  }
  for (std::size_t i = 1; i < gazes.size(); ++i) {
    EXPECT_NEAR(std::fabs(geo::normalize_deg(gazes[i] - gazes[i - 1])), sweep, 0.01)
        << "the view moves with the body on each cycle of the search (cycle " << i << ")";
  }
}

}  // namespace
}  // namespace hamr::agent::sequencer
