#include "agent/sequencer/sequencer.hpp"

#include "agent/controller/behaviors/situation.hpp"
#include "agent/deliberator/deliberator.hpp"

#include <gtest/gtest.h>

#include "rcss/geometry/angles.hpp"
#include "sim/physics/simulator.hpp"
#include "tests/agent/sequencer/sim_loop.hpp"
#include "tests/sim/physics/sim_fixture.hpp"

#include <algorithm>
#include <array>
#include <memory>
#include <variant>
#include <vector>

// The Sequencer and its behaviors in closed loop with hamr-sim's simulation
// core: the robot reads the true state of a crafted sim World (as a perfect
// world model would give it), its vote's commands are executed by the
// Simulator, and the outcome is checked against the model's promises —
// up to a half of eleven robots against eleven ball chasers.

namespace hamr::agent::sequencer {
namespace {

namespace geo = rcss::geometry;
using controller::State;
using testing::execute;
using testing::model_for;
using testing::true_state;
using sim::testing::make_test_world;
using sim::testing::noiseless_params;
using sim::testing::place;
using sim::testing::RecordingListener;

TEST(SequencerSimTest, KickToDeliversTheBallAtItsEndSpeed) {
  auto world = make_test_world(noiseless_params());
  RecordingListener listener;
  sim::physics::Simulator sim(world, listener);
  auto& me = place(world, rcss::Side::Left, 7, {0.0, 0.0});
  world.play_mode = rcss::PlayMode::PlayOn;
  world.ball.pos = {0.5, 0.0};
  const auto model = model_for(world);
  controller::behaviors::KickTo kick("kick_to", model);
  kick.set_target({20.5, 0.0}, 0.5, 1.0);
  execute(sim, me, kick.gen_action(true_state(world, me)));
  double speed_at_target = -1.0;
  for (int cycle = 0; cycle < 40 && speed_at_target < 0.0; ++cycle) {
    const double before = world.ball.vel.norm();
    sim.step();
    if (world.ball.pos.x() >= 20.5) {
      speed_at_target = before;
    }
  }
  // The ball crosses the target 20 m on at about the asked-for 0.5/cycle
  // (within one cycle's decay).
  EXPECT_NEAR(speed_at_target, 0.5, 0.04);
  EXPECT_NEAR(world.ball.pos.y(), 0.0, 1e-9);
}

TEST(SequencerSimTest, ALoneStrikerScores) {
  auto world = make_test_world(noiseless_params());
  RecordingListener listener;
  sim::physics::Simulator sim(world, listener);
  auto& me = place(world, rcss::Side::Left, 9, {20.0, 8.0}, geo::deg_to_rad(90.0));
  world.play_mode = rcss::PlayMode::PlayOn;
  world.ball.pos = {28.0, 0.0};
  Sequencer sequencer(model_for(world));
  Play play;
  play.type = PlayType::Scoring;
  play.formation = FormationKind::F244;
  sequencer.set_play(play);
  for (int cycle = 0; cycle < 150 && world.team(rcss::Side::Left).score == 0; ++cycle) {
    execute(sim, me, sequencer.run_play(true_state(world, me)));
    sim.step();
  }
  EXPECT_EQ(world.team(rcss::Side::Left).score, 1);
}

TEST(SequencerSimTest, GoalieCatchesAShotAndKicksOut) {
  auto world = make_test_world(noiseless_params());
  RecordingListener listener;
  sim::physics::Simulator sim(world, listener);
  auto& goalie = place(world, rcss::Side::Left, 1, {-50.0, 0.0}, 0.0, true);
  world.play_mode = rcss::PlayMode::PlayOn;
  world.ball.pos = {-35.0, 3.0};
  world.ball.vel = {-2.0, -0.1};
  deliberator::Deliberator deliberator(model_for(world));
  bool caught = false;
  for (int cycle = 0; cycle < 100; ++cycle) {
    const auto vote = deliberator.step(true_state(world, goalie)).vote;
    execute(sim, goalie, vote);
    sim.step();
    caught = caught || world.ball_holder.has_value();
    if (caught && world.play_mode == rcss::PlayMode::PlayOn && world.ball.pos.x() > -30.0) {
      break;
    }
  }
  EXPECT_TRUE(caught);
  EXPECT_EQ(world.team(rcss::Side::Right).score, 0);
  // Kicked out of our third after the catch.
  EXPECT_GT(world.ball.pos.x(), -30.0);
}


// The HLWM facts a perfect world model would derive, from distances to the
// ball (a stand-in for cycles).
void fill_high_level(const sim::world::World& world, const sim::world::Player& me, State& state) {
  using controller::behaviors::ModeOwner;
  using PS = world::PlaySituation;
  const ModeOwner owner = controller::behaviors::mode_owner(state);
  const bool us = owner == ModeOwner::Us;
  PS situation = PS::PlayOn;
  switch (world.play_mode) {
    case rcss::PlayMode::BeforeKickOff:
      situation = PS::BeforeKickOff;
      break;
    case rcss::PlayMode::KickOffL:
    case rcss::PlayMode::KickOffR:
      situation = us ? PS::KickOffUs : PS::KickOffThem;
      break;
    case rcss::PlayMode::KickInL:
    case rcss::PlayMode::KickInR:
      situation = us ? PS::KickInUs : PS::KickInThem;
      break;
    case rcss::PlayMode::CornerKickL:
    case rcss::PlayMode::CornerKickR:
      situation = us ? PS::CornerKickUs : PS::CornerKickThem;
      break;
    case rcss::PlayMode::GoalKickL:
    case rcss::PlayMode::GoalKickR:
      situation = us ? PS::GoalKickUs : PS::GoalKickThem;
      break;
    case rcss::PlayMode::GoalL:
    case rcss::PlayMode::GoalR:
      situation = us ? PS::GoalThem : PS::GoalUs;
      break;
    default:
      situation = owner == ModeOwner::None ? PS::PlayOn : (us ? PS::FreeKickUs : PS::FreeKickThem);
      break;
  }
  state.high_level.situation = situation;
  double ours = 1e9;
  double theirs = 1e9;
  for (const auto& player : world.players) {
    if (!player.connected) {
      continue;
    }
    const double distance = (player.pos - world.ball.pos).norm();
    if (player.side != me.side) {
      theirs = std::min(theirs, distance);
    } else if (distance < ours) {
      ours = distance;
      state.high_level.fastest_teammate = player.unum;
    }
  }
  state.high_level.possession = ours < theirs ? world::Possession::Us : world::Possession::Them;
  state.high_level.teammate_cycles = static_cast<int>(ours);
  state.high_level.opponent_cycles = static_cast<int>(theirs);
  state.high_level.self_cycles = static_cast<int>((me.pos - world.ball.pos).norm());
}

// The spot of a right-team chaser in its own frame: three lines of three.
Eigen::Vector2d chaser_spot(int unum) {
  return {-30.0 + 6.0 * ((unum - 1) / 3), -20.0 + 20.0 * ((unum - 1) % 3)};
}

// A chaser of the right team (the "chase the ball, kick at goal" baseline):
// the one nearest the ball runs to it and kicks it at the left goal at full
// power; the others go back to their spots. Returns true when it kicked.
bool chase(sim::physics::Simulator& sim, const sim::world::World& world, sim::world::Player& p,
           bool nearest) {
  const Eigen::Vector2d ball = world.ball.pos;
  const Eigen::Vector2d target = nearest ? ball : Eigen::Vector2d(-chaser_spot(p.unum));
  const Eigen::Vector2d rel = target - p.pos;
  const double turn = geo::rad_to_deg(geo::normalize_rad(geo::angle_of(rel) - p.body));
  if (nearest && (ball - p.pos).norm() < 1.0) {
    const double goal = geo::angle_of(Eigen::Vector2d(-52.5, 0.0) - ball);
    sim.kick(p, 100.0, geo::rad_to_deg(geo::normalize_rad(goal - p.body)));
    return true;
  }
  if (rel.norm() > 1.0) {
    if (std::abs(turn) > 10.0) {
      sim.turn(p, turn * (1.0 + 5.0 * p.vel.norm()));
    } else {
      sim.dash(p, 100.0);
    }
  }
  return false;
}

bool chasers_may_play(rcss::PlayMode mode) {
  return mode == rcss::PlayMode::PlayOn || mode == rcss::PlayMode::KickOffR ||
         mode == rcss::PlayMode::KickInR || mode == rcss::PlayMode::FreeKickR ||
         mode == rcss::PlayMode::CornerKickR || mode == rcss::PlayMode::GoalKickR;
}

// One half (3000 steps) of eleven robots against eleven chasers with the
// server's default noise, seeded with `seed`; returns {our goals, theirs,
// chaser kicks}.
std::array<int, 3> play_half(unsigned seed) {
  auto world = make_test_world(rcss::params::ServerParams{}, 1, seed);
  RecordingListener listener;
  sim::physics::Simulator sim(world, listener);
  std::vector<std::unique_ptr<deliberator::Deliberator>> robots;
  for (int unum = 1; unum <= 11; ++unum) {
    place(world, rcss::Side::Left, unum, {-52.0 + unum, -34.0}, 0.0, unum == 1);
    auto& chaser = place(world, rcss::Side::Right, unum, {52.0 - unum, 34.0}, geo::kPi, unum == 1);
    sim.move(chaser, chaser_spot(unum).x(), chaser_spot(unum).y());
    robots.push_back(std::make_unique<deliberator::Deliberator>(model_for(world)));
  }
  int chaser_kicks = 0;
  for (int step = 0; step < 3000; ++step) {
    if (step == 5) {
      sim.kick_off();
    }
    int nearest = 0;
    double best = 1e9;
    for (int unum = 1; unum <= 11; ++unum) {
      const double distance = (world.player(rcss::Side::Right, unum).pos - world.ball.pos).norm();
      if (distance < best) {
        best = distance;
        nearest = unum;
      }
    }
    for (int unum = 1; unum <= 11; ++unum) {
      auto& me = world.player(rcss::Side::Left, unum);
      State state = true_state(world, me);
      fill_high_level(world, me, state);
      const auto vote = robots[static_cast<std::size_t>(unum - 1)]->step(state).vote;
      if (vote.action.body && std::holds_alternative<rcss::commands::Move>(*vote.action.body)) {
        const auto& move = std::get<rcss::commands::Move>(*vote.action.body);
        sim.move(me, move.x, move.y);
      } else {
        execute(sim, me, vote);
      }
      if (chasers_may_play(world.play_mode)) {
        chaser_kicks += chase(sim, world, world.player(rcss::Side::Right, unum), unum == nearest) ? 1 : 0;
      }
    }
    sim.step();
  }
  return {world.team(rcss::Side::Left).score, world.team(rcss::Side::Right).score, chaser_kicks};
}

TEST(SequencerSimTest, ElevenRobotsOutscoreElevenChasersOverAHalf) {
  for (const unsigned seed : {1U, 2U, 3U}) {
    const auto [ours, theirs, chaser_kicks] = play_half(seed);
    // The chasers did play (they kicked), but the robots scored more.
    EXPECT_GT(chaser_kicks, 0) << seed;
    EXPECT_GT(ours, theirs) << seed;
  }
}


// Issue 15: with an opponent on the ball in our half the back line stands as
// one flat line between the ball and our goal and steps with the ball. Five
// robots (a midfielder nearest the ball, the back four) play on hamr-sim's
// model against one opponent who dribbles the ball from x = −5 to x = −19;
// before the back line, the back four each ran to a cover point on the
// ball's line to our goal and met on one spot.
TEST(SequencerSimTest, TheBackLineHoldsItsShapeAndStepsWithTheBall) {
  auto world = make_test_world(noiseless_params());
  RecordingListener listener;
  sim::physics::Simulator sim(world, listener);
  const std::array<int, 5> unums = {2, 3, 4, 5, 7};
  std::vector<std::unique_ptr<deliberator::Deliberator>> robots;
  for (const int unum : unums) {
    place(world, rcss::Side::Left, unum, {-40.0, -24.0 + 8.0 * unum}, 0.0);
    robots.push_back(std::make_unique<deliberator::Deliberator>(model_for(world)));
  }
  world.player(rcss::Side::Left, 7).pos = {-2.0, 6.0};
  auto& holder = place(world, rcss::Side::Right, 9, {-4.5, 8.0}, geo::kPi);
  world.ball.pos = {-5.0, 8.0};
  world.play_mode = rcss::PlayMode::PlayOn;
  const auto line_of = [&](std::size_t robot) {
    const auto& play = robots[robot]->sequencer().play();
    return play && Formation::of(play->formation).base(unums[robot]).x() <= -30.0;
  };
  for (int step = 0; step < 200; ++step) {
    // The opponent carries the ball 0.07 m a cycle towards our goal, to
    // x = −19 (beyond it a second defender would go to block him).
    world.ball.pos = {-5.0 - 0.07 * step, 8.0};
    world.ball.vel = Eigen::Vector2d::Zero();
    holder.pos = world.ball.pos + Eigen::Vector2d(0.5, 0.0);
    for (std::size_t robot = 0; robot < unums.size(); ++robot) {
      auto& me = world.player(rcss::Side::Left, unums[robot]);
      State state = true_state(world, me);
      fill_high_level(world, me, state);
      // The midfielder is the one going to the ball.
      state.high_level.fastest_teammate = 7;
      state.high_level.possession = world::Possession::Them;
      execute(sim, me, robots[robot]->step(state).vote);
    }
    sim.step();
    if (step != 120 && step != 199) {
      continue;
    }
    // Every 80 cycles after they had time to get there: the back line's
    // players stand in one line (x within 2.5 m), at least 6 m apart, goal
    // side of the ball and within 4 m of their spot for this ball.
    double lowest = 1e9;
    double highest = -1e9;
    std::vector<double> ys;
    for (std::size_t robot = 0; robot < unums.size(); ++robot) {
      if (!line_of(robot)) {
        continue;
      }
      const auto& me = world.player(rcss::Side::Left, unums[robot]);
      const Eigen::Vector2d spot = Formation::of(robots[robot]->sequencer().play()->formation)
                                       .home(unums[robot], world.ball.pos, 0.0);
      EXPECT_LT((me.pos - spot).norm(), 4.0) << unums[robot] << " at step " << step;
      EXPECT_LT(me.pos.x(), world.ball.pos.x() - 4.0) << unums[robot];
      lowest = std::min(lowest, me.pos.x());
      highest = std::max(highest, me.pos.x());
      ys.push_back(me.pos.y());
    }
    ASSERT_GE(ys.size(), 2U);
    EXPECT_LT(highest - lowest, 2.5) << step;
    std::sort(ys.begin(), ys.end());
    for (std::size_t i = 1; i < ys.size(); ++i) {
      EXPECT_GT(ys[i] - ys[i - 1], 6.0) << step;
    }
  }
}

}  // namespace
}  // namespace hamr::agent::sequencer
