#include "agent/controller/behaviors/block_ball_holder.hpp"
#include "agent/controller/behaviors/clear_ball.hpp"
#include "agent/controller/behaviors/direct_pass.hpp"
#include "agent/controller/behaviors/dribble.hpp"
#include "agent/controller/behaviors/hold_ball.hpp"
#include "agent/controller/behaviors/intercept.hpp"
#include "agent/controller/behaviors/kick_planner.hpp"
#include "agent/controller/behaviors/kick_to.hpp"
#include "agent/controller/behaviors/search_ball.hpp"
#include "agent/controller/behaviors/tackle.hpp"

#include <gtest/gtest.h>

#include "rcss/geometry/angles.hpp"
#include "sim/physics/simulator.hpp"
#include "sim/sensors/see_schedule.hpp"
#include "tests/agent/sequencer/sim_loop.hpp"
#include "tests/sim/physics/sim_fixture.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

// The Controller's skills checked against hamr-sim's simulation core, with
// every noise source off: the interception cycle the model predicts is the
// one a simulated chase gets the ball at, and a kick sequence gives the
// ball the speed the kick planner promised.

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

struct Chase {
  Eigen::Vector2d self;
  double body_deg;
  Eigen::Vector2d ball;
  Eigen::Vector2d ball_velocity;
};

// The first cycle (at most `limit`) at which the robot, executing
// `policy(model, state)`'s vote every cycle, has the ball kickable.
template <class Policy>
std::optional<int> first_kickable(const Chase& setup, Policy policy, int limit) {
  auto world = make_test_world(noiseless_params());
  RecordingListener listener;
  sim::physics::Simulator sim(world, listener);
  auto& me = place(world, rcss::Side::Left, 7, setup.self, geo::deg_to_rad(setup.body_deg));
  world.play_mode = rcss::PlayMode::PlayOn;
  world.ball.pos = setup.ball;
  world.ball.vel = setup.ball_velocity;
  const auto model = model_for(world);
  for (int cycle = 0; cycle <= limit; ++cycle) {
    const auto state = true_state(world, me);
    if (model.kickable(state)) {
      return cycle;
    }
    execute(sim, me, policy(model, state));
    sim.step();
  }
  return std::nullopt;
}

// A policy that sends `command(state)` as its body command.
template <class Command>
auto sending(Command command) {
  return [command](const beh::BodyModel&, const controller::State& state) {
    controller::Vote vote;
    vote.action.body = command(state);
    return vote;
  };
}

// The first cycle at which the robot, running the Intercept behavior every
// cycle, has the ball kickable; nothing within 60 cycles. `predicted` gets
// the cycle BodyModel::intercept promised at the start.
std::optional<int> chase(const Chase& setup, int* predicted) {
  *predicted = 0;
  std::optional<beh::Intercept> intercept;
  return first_kickable(
      setup,
      [&](const beh::BodyModel& model, const controller::State& state) {
        if (!intercept) {
          intercept.emplace("intercept", model);
          const auto plan = model.intercept(state, 60);
          *predicted = plan ? plan->cycles : -1;
        }
        return intercept->gen_action(state);
      },
      60);
}

TEST(SkillsSimTest, TheInterceptionCycleIsTheCycleASimulatedChaseGetsTheBall) {
  const std::vector<Chase> setups = {
      // Ball rolling across in front, facing it; then facing away.
      {{0, 0}, 90.0, {10, -10}, {0, 1.5}},
      {{0, 0}, -90.0, {10, -10}, {0, 1.5}},
      // A pass coming straight at us, and one we run onto from behind.
      {{0, 0}, 0.0, {20, 0}, {-2.0, 0}},
      {{0, 0}, 0.0, {-3, 2}, {2.2, 0}},
      // A slow ball far off, a ball at rest behind us.
      {{-10, 5}, 45.0, {5, -5}, {0.5, 0.3}},
      {{0, 0}, 0.0, {-6, 0}, {0, 0}},
  };
  for (const auto& setup : setups) {
    int predicted = -1;
    const auto actual = chase(setup, &predicted);
    ASSERT_TRUE(actual) << "ball at " << setup.ball.transpose();
    ASSERT_GE(predicted, 0);
    // The model's cycle, give or take one (the chase's last dashes are cut
    // so as not to overshoot; the model counts full ones).
    EXPECT_NEAR(*actual, predicted, 1) << "ball at " << setup.ball.transpose();
  }
}

// The fastest of the simple chases the simulator allows, found by trying
// them all on it: turning (as many full turns as it takes) to a fixed
// direction, every 2°, then dashing forward at full power; dashing at full
// power in a fixed direction off the body, every 5°, without turning; and
// standing still. The first cycle any of them has the ball kickable.
std::optional<int> fastest_simple_chase(const Chase& setup, int limit) {
  const double inertia =
      rcss::params::PlayerType::from_defaults(noiseless_params()).inertia_moment;
  std::optional<int> best;
  const auto keep = [&](std::optional<int> cycle) {
    if (cycle && (!best || *cycle < *best)) {
      best = cycle;
    }
  };
  for (int aim = 0; aim < 360; aim += 2) {
    keep(first_kickable(
        setup,
        sending([aim, inertia](const controller::State& state) -> controller::BodyCommand {
          const double off = geo::normalize_deg(aim - state.self_body_deg);
          if (std::fabs(off) > 0.5) {
            return rcss::commands::Turn{std::clamp(
                off * (1.0 + inertia * state.self_velocity.norm()), -180.0, 180.0)};
          }
          return rcss::commands::Dash{100.0, std::nullopt};
        }),
        limit));
  }
  for (int direction = -180; direction < 180; direction += 5) {
    keep(first_kickable(
        setup,
        sending([direction](const controller::State&) -> controller::BodyCommand {
          return rcss::commands::Dash{100.0, static_cast<double>(direction)};
        }),
        limit));
  }
  keep(first_kickable(
      setup,
      sending([](const controller::State&) -> controller::BodyCommand {
        return rcss::commands::Turn{0.0};
      }),
      limit));
  return best;
}

TEST(SkillsSimTest, TheChaseIsAsFastAsTheFastestSimpleChaseOnTheSimulator) {
  // Robots running Intercept get the ball no later than the fastest of the
  // simple chases tried on the simulator itself (the server's dash, turn,
  // omni-dash and decay, no noise) — before, Intercept turned whenever the
  // ball's point was 5° off its body and only ever dashed forward: a ball
  // 6 m ahead and 0.6 m aside took 7 cycles where dashing on gets it in 6,
  // a ball 1.6 m behind 3 where a back dash gets it in 2.
  const std::vector<Chase> setups = {
      {{0, 0}, 0.0, {6, 0.6}, {0, 0}},
      {{0, 0}, 0.0, {-1.6, 0}, {0, 0}},
      {{0, 0}, 0.0, {0, 1.6}, {0, 0}},
      {{0, 0}, 30.0, {-1.2, -1.0}, {0, 0}},
      {{0, 0}, 90.0, {10, -10}, {0, 1.5}},
      {{0, 0}, -90.0, {10, -10}, {0, 1.5}},
      {{0, 0}, 0.0, {20, 0}, {-2.0, 0}},
      {{0, 0}, 0.0, {-3, 2}, {2.2, 0}},
      {{0, 0}, 0.0, {8, -3}, {0, 0.6}},
      {{0, 0}, 0.0, {3, 0}, {-1.2, 0}},
  };
  for (const auto& setup : setups) {
    const auto fastest = fastest_simple_chase(setup, 40);
    ASSERT_TRUE(fastest) << "ball at " << setup.ball.transpose();
    int predicted = -1;
    const auto actual = chase(setup, &predicted);
    ASSERT_TRUE(actual) << "ball at " << setup.ball.transpose();
    EXPECT_LE(*actual, *fastest) << "ball at " << setup.ball.transpose();
    // The plan aims 0.1 m inside the kickable area, so it may promise a
    // cycle more than the chase takes, never one less.
    EXPECT_GE(predicted, *actual) << "ball at " << setup.ball.transpose();
    EXPECT_LE(predicted, *actual + 1) << "ball at " << setup.ball.transpose();
  }
}

// Kicks the ball with the planner's sequence for `wanted` (re-planned each
// cycle, as the behaviors do) until the ball has left; returns the ball's
// speed right after the last kick and the number of kicks.
std::pair<double, int> kick_sequence(const Eigen::Vector2d& ball, const Eigen::Vector2d& wanted,
                                     double* promised) {
  auto world = make_test_world(noiseless_params());
  RecordingListener listener;
  sim::physics::Simulator sim(world, listener);
  auto& me = place(world, rcss::Side::Left, 7, {0.0, 0.0}, 0.0);
  world.play_mode = rcss::PlayMode::PlayOn;
  world.ball.pos = ball;
  const auto model = model_for(world);
  const auto start = true_state(world, me);
  *promised = beh::KickPlanner(model, start).plan(wanted)->final_velocity.norm();
  int kicks = 0;
  double speed = 0.0;
  while (kicks < 3) {
    const auto state = true_state(world, me);
    const auto plan = beh::KickPlanner(model, state).plan(wanted);
    if (!plan) {
      break;
    }
    controller::Vote vote;
    vote.action.body = plan->kick;
    execute(sim, me, vote);
    ++kicks;
    sim.step();
    speed = world.ball.vel.norm() / world.params.ball_decay;
    if (plan->steps == 1) {
      break;
    }
  }
  return {speed, kicks};
}

TEST(SkillsSimTest, AKickSequenceGivesTheBallThePlannedSpeed) {
  const auto world = make_test_world(noiseless_params());
  const auto model = model_for(world);
  // Ball 0.9 m behind, 2.6 m/cycle wanted straight ahead: one kick gets
  // 1.528; two kicks, the first bringing the ball round in front, get it.
  double promised = 0.0;
  auto [speed, kicks] = kick_sequence({-0.9, 0.0}, {2.6, 0.0}, &promised);
  EXPECT_EQ(kicks, 2);
  EXPECT_NEAR(promised, 2.6, 1e-9);
  EXPECT_NEAR(speed, 2.6, 1e-6);
  // Ball beside the body, the fastest shot ahead: two kicks beat one.
  std::tie(speed, kicks) = kick_sequence({0.0, 0.8}, {3.0, 0.0}, &promised);
  EXPECT_EQ(kicks, 2);
  EXPECT_NEAR(speed, promised, 1e-6);
  auto world_one = make_test_world(noiseless_params());
  auto& me = place(world_one, rcss::Side::Left, 7, {0.0, 0.0}, 0.0);
  world_one.ball.pos = {0.0, 0.8};
  const auto one_state = true_state(world_one, me);
  const double one_kick =
      beh::KickPlanner(model, one_state).plan({3.0, 0.0}, 1)->final_velocity.norm();
  EXPECT_GT(speed, one_kick + 0.2);
  // Ball in front, an easy pass: one kick, at exactly that speed.
  std::tie(speed, kicks) = kick_sequence({0.5, 0.0}, {1.5, 0.5}, &promised);
  EXPECT_EQ(kicks, 1);
  EXPECT_NEAR(speed, std::hypot(1.5, 0.5), 1e-6);
}

TEST(SkillsSimTest, ATackleGivesTheBallThePredictedVelocity) {
  // Running back beside a dribbler who has the ball kickable, the ball in
  // front (1.2 m: p = 1 − 0.6^6 = 0.95) rolling towards our goal: the
  // tackle the behavior picks leaves the ball with the velocity its model
  // predicted, away from our goal. The tackle succeeds by
  // chance: five seeds, each success checked, most of them successes.
  int successes = 0;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    auto world = make_test_world(noiseless_params(), 1, seed);
    RecordingListener listener;
    sim::physics::Simulator sim(world, listener);
    auto& me = place(world, rcss::Side::Left, 4, {-30.0, 0.0}, geo::deg_to_rad(180.0));
    place(world, rcss::Side::Right, 9, {-31.0, 0.9}, geo::deg_to_rad(180.0));
    world.play_mode = rcss::PlayMode::PlayOn;
    world.ball.pos = {-31.2, 0.0};
    world.ball.vel = {-0.5, 0.0};
    const auto model = model_for(world);
    beh::Tackle tackle("tackle", model);
    const auto state = true_state(world, me);
    const auto choice = tackle.best_direction(state);
    ASSERT_TRUE(choice);
    const auto vote = tackle.gen_action(state);
    ASSERT_TRUE(vote.action.body);
    ASSERT_TRUE(std::holds_alternative<rcss::commands::Tackle>(*vote.action.body));
    execute(sim, me, vote);
    sim.step();
    ASSERT_EQ(me.counts.tackle, 1);
    if ((me.state & sim::world::state_bits::kTackleFault) != 0U) {
      continue;
    }
    ++successes;
    const Eigen::Vector2d after = world.ball.vel / world.params.ball_decay;
    EXPECT_NEAR((after - choice->ball_velocity).norm(), 0.0, 1e-6) << seed;
    // Its course turns well away (> 45°) from our goal, where the dribble
    // was taking it.
    const Eigen::Vector2d to_goal = Eigen::Vector2d(-52.5, 0.0) - Eigen::Vector2d(-31.2, 0.0);
    EXPECT_LT(after.normalized().dot(to_goal.normalized()), std::cos(geo::deg_to_rad(45.0)))
        << seed << ": " << after.transpose();
  }
  EXPECT_GE(successes, 4);
}

TEST(SkillsSimTest, ADribbleKickIsOursAgainWhenTheRacePredicted) {
  // The dribble's kick, then Intercept every cycle: the robot has the ball
  // kickable again by the cycle the race promised (give or take one, as
  // for the interception), ahead of an opponent standing off the line.
  for (const Eigen::Vector2d& opponent : {Eigen::Vector2d(40.0, 30.0), Eigen::Vector2d(5.0, 0.5)}) {
    auto world = make_test_world(noiseless_params());
    RecordingListener listener;
    sim::physics::Simulator sim(world, listener);
    auto& me = place(world, rcss::Side::Left, 7, {0.0, 0.0}, 0.0);
    auto& them = place(world, rcss::Side::Right, 4, opponent, geo::deg_to_rad(180.0));
    world.play_mode = rcss::PlayMode::PlayOn;
    world.ball.pos = {0.5, 0.0};
    const auto model = model_for(world);
    beh::Dribble dribble("dribble", model);
    beh::Intercept intercept("intercept", model);
    const auto plan = dribble.safe_plan(true_state(world, me));
    ASSERT_TRUE(plan) << opponent.transpose();
    execute(sim, me, dribble.gen_action(true_state(world, me)));
    sim.step();
    EXPECT_NEAR((world.ball.vel / world.params.ball_decay - plan->velocity).norm(), 0.0, 1e-6);
    std::optional<int> back;
    for (int cycle = 0; cycle <= 20 && !back; ++cycle) {
      const auto state = true_state(world, me);
      if (model.kickable(state)) {
        back = cycle;
        break;
      }
      EXPECT_GT((world.ball.pos - them.pos).norm(), model.kickable_area()) << cycle;
      execute(sim, me, intercept.gen_action(state));
      sim.step();
    }
    ASSERT_TRUE(back) << opponent.transpose();
    EXPECT_NEAR(*back, plan->cycles, 1) << opponent.transpose();
  }
}

// Who of a pass's receiver (left 9) and an opponent (right 5), both running
// Intercept every cycle after the kick, has the ball kickable first, and
// after how many cycles: {true = receiver, cycles}, a tie the opponent's;
// nothing within 30.
std::optional<std::pair<bool, int>> pass_race(sim::physics::Simulator& sim,
                                              sim::world::World& world,
                                              const beh::BodyModel& model) {
  auto& mate = world.player(rcss::Side::Left, 9);
  auto& them = world.player(rcss::Side::Right, 5);
  beh::Intercept mate_intercept("intercept", model);
  beh::Intercept their_intercept("intercept", model);
  for (int cycle = 1; cycle <= 30; ++cycle) {
    // Positions and bodies in the global frame: Intercept needs only a
    // consistent one, so the right-side opponent's true state serves.
    const auto mate_state = true_state(world, mate);
    const auto their_state = true_state(world, them);
    // Both at once is his (the race calls a tie contested).
    if (model.kickable(their_state)) {
      return std::pair{false, cycle};
    }
    if (model.kickable(mate_state)) {
      return std::pair{true, cycle};
    }
    execute(sim, mate, mate_intercept.gen_action(mate_state));
    execute(sim, them, their_intercept.gen_action(their_state));
    sim.step();
  }
  return std::nullopt;
}

TEST(SkillsSimTest, AFasterPassBeatsTheOpponentASlowOneLosesTo) {
  // We (7) pass 15 m to 9; an opponent 5 m off the middle of the lane runs
  // for the ball. The pass the race chose (arriving at 1.6, first speed
  // 2.5) is 9's by the cycle the race promised, before the opponent's; the
  // slower pass of before (arriving at 1.0) is not 9's: the opponent has it
  // kickable by then.
  for (const bool chosen : {true, false}) {
    auto world = make_test_world(noiseless_params());
    RecordingListener listener;
    sim::physics::Simulator sim(world, listener);
    auto& me = place(world, rcss::Side::Left, 7, {0.0, 0.0}, 0.0);
    place(world, rcss::Side::Left, 9, {15.5, 0.0}, geo::kPi);
    // Facing where he would meet the slow ball (the race charges him no
    // turn: his body is not in our estimate).
    place(world, rcss::Side::Right, 5, {9.0, 5.0}, geo::deg_to_rad(-80.0));
    // Their goalie and a defender far off, who set the offside line at 30.
    place(world, rcss::Side::Right, 1, {50.0, 0.0}, geo::kPi);
    place(world, rcss::Side::Right, 2, {30.0, -20.0}, geo::kPi);
    world.play_mode = rcss::PlayMode::PlayOn;
    world.ball.pos = {0.5, 0.0};
    const auto model = model_for(world);
    beh::DirectPass pass("direct_pass", model);
    const auto state = true_state(world, me);
    const auto choice = pass.choose(state);
    ASSERT_TRUE(choice);
    ASSERT_EQ(choice->receiver, 9);
    EXPECT_NEAR(choice->end_speed, 1.6, 1e-12);
    const auto vote = chosen ? pass.gen_action(state)
                             : beh::kick_vote(model, state, choice->point, 1.0, 0.5);
    execute(sim, me, vote);
    sim.step();
    const auto winner = pass_race(sim, world, model);
    ASSERT_TRUE(winner) << chosen;
    EXPECT_EQ(winner->first, chosen);
    if (chosen) {
      EXPECT_NEAR(winner->second, choice->received, 1);
    }
  }
}

TEST(SkillsSimTest, AClearanceGoesBesideTheOpponentOnItsLine) {
  // We (7) clear from our third; an opponent 5 m out on the clearance's
  // usual line (30 m upfield towards the near touch line) runs Intercept
  // from the kick on. Kicked along that line the ball is his within 12
  // cycles; ClearBall's raced direction keeps it from him that long.
  for (const bool raced : {true, false}) {
    auto world = make_test_world(noiseless_params());
    RecordingListener listener;
    sim::physics::Simulator sim(world, listener);
    auto& me = place(world, rcss::Side::Left, 7, {-40.5, 5.0}, geo::deg_to_rad(35.0));
    const Eigen::Vector2d from{-40.0, 5.0};
    const double aim = geo::angle_of(beh::ClearBall::target(from) - from);
    auto& them = place(world, rcss::Side::Right, 9, from + geo::polar(5.0, aim), aim + geo::kPi);
    world.play_mode = rcss::PlayMode::PlayOn;
    world.ball.pos = from;
    const auto model = model_for(world);
    beh::ClearBall clear("clear", model);
    int kicks = 0;
    while (model.kickable(true_state(world, me)) && kicks < 3) {
      const auto state = true_state(world, me);
      execute(sim, me,
              raced ? clear.gen_action(state)
                    : beh::kick_vote(model, state, beh::ClearBall::target(from),
                                     model.server().ball_speed_max, 0.8));
      sim.step();
      ++kicks;
    }
    ASSERT_FALSE(model.kickable(true_state(world, me))) << raced;
    beh::Intercept intercept("intercept", model);
    std::optional<int> his;
    for (int cycle = 1; cycle <= 12 && !his; ++cycle) {
      const auto state = true_state(world, them);
      if (model.kickable(state)) {
        his = cycle;
      }
      execute(sim, them, intercept.gen_action(state));
      sim.step();
    }
    EXPECT_EQ(his.has_value(), !raced) << (raced ? "raced" : "along the line");
  }
}

TEST(SkillsSimTest, AClearanceGoesWhereATeamMateHasItFirst) {
  // We (7) clear from our third: an opponent (right 6) stands 8 m out on the
  // clearance's usual line, another (right 5) 34 m out 25° upfield of it, our
  // 9 is 18 m out 45° the other side. Raced against the opponents alone the
  // clearance went beside the first, where the second, running Intercept,
  // had it long before 9; ClearBall now kicks it 9's way, and with 9 and
  // right 5 both running Intercept after the kick, 9 has it first, within
  // the turns the race does not charge him of when it promised.
  auto world = make_test_world(noiseless_params());
  RecordingListener listener;
  sim::physics::Simulator sim(world, listener);
  const Eigen::Vector2d from{-40.0, 5.0};
  const double aim = geo::angle_of(beh::ClearBall::target(from) - from);
  auto& me = place(world, rcss::Side::Left, 7, from - Eigen::Vector2d(0.5, 0.0), aim);
  place(world, rcss::Side::Left, 9, from + geo::polar(18.0, aim + geo::deg_to_rad(45.0)), aim);
  place(world, rcss::Side::Right, 6, from + geo::polar(8.0, aim), aim + geo::kPi);
  place(world, rcss::Side::Right, 5, from + geo::polar(34.0, aim - geo::deg_to_rad(25.0)),
        aim + geo::kPi);
  world.play_mode = rcss::PlayMode::PlayOn;
  world.ball.pos = from;
  const auto model = model_for(world);
  beh::ClearBall clear("clear", model);
  const auto choice = clear.choose(true_state(world, me));
  ASSERT_TRUE(choice);
  ASSERT_TRUE(choice->teammate_cycle) << "no clearance is ours";
  int kicks = 0;
  while (model.kickable(true_state(world, me)) && kicks < 3) {
    execute(sim, me, clear.gen_action(true_state(world, me)));
    sim.step();
    ++kicks;
  }
  ASSERT_FALSE(model.kickable(true_state(world, me)));
  const auto winner = pass_race(sim, world, model);
  ASSERT_TRUE(winner);
  EXPECT_TRUE(winner->first) << "right 5 has it after " << winner->second << " cycles";
  // The race charges him no turn (true_state leaves team-mates' bodies
  // unknown); he turns to the ball's side first.
  EXPECT_NEAR(winner->second + kicks - 1, *choice->teammate_cycle, 3);
}

TEST(SkillsSimTest, HoldBallKeepsTheBallOutOfAPressersReach) {
  // An opponent 1.6 m ahead runs Intercept at our ball every cycle while we
  // hold it: after each hold kick the ball is where HoldBall aimed it,
  // within our kickable area and outside his, for as long as it finds a
  // spot (the first two cycles; then he is too close for any).
  auto world = make_test_world(noiseless_params());
  RecordingListener listener;
  sim::physics::Simulator sim(world, listener);
  auto& me = place(world, rcss::Side::Left, 7, {0.0, 0.0}, 0.0);
  auto& them = place(world, rcss::Side::Right, 5, {2.1, 0.0}, geo::kPi);
  world.play_mode = rcss::PlayMode::PlayOn;
  world.ball.pos = {0.5, 0.0};
  const auto model = model_for(world);
  beh::HoldBall hold("hold_ball", model);
  beh::Intercept intercept("intercept", model);
  int held = 0;
  for (int cycle = 0; cycle < 10; ++cycle) {
    const auto state = true_state(world, me);
    const auto keep = hold.keep_spot(state);
    if (!keep) {
      break;
    }
    execute(sim, me, hold.gen_action(state));
    execute(sim, them, intercept.gen_action(true_state(world, them)));
    sim.step();
    EXPECT_NEAR((world.ball.pos - keep->spot).norm(), 0.0, 1e-6) << cycle;
    EXPECT_LE((world.ball.pos - me.pos).norm(), model.kickable_area()) << cycle;
    EXPECT_GT((world.ball.pos - them.pos).norm(), model.kickable_area()) << cycle;
    ++held;
  }
  EXPECT_GE(held, 2);
}

// A dribbler of theirs carries the ball straight at our goal from 32.5 m
// out (he kicks it 1 m ahead, then dashes at full power to it again, about
// 0.75 m a cycle); our defender starts beside him, level with the ball
// and 2.5 m off his line, facing our goal. Running BlockBallHolder every
// cycle, he is on the ball's line to our goal, between it and the goal,
// before the ball is 16 m from it.
std::optional<double> block_a_dribbler() {
  auto world = make_test_world(noiseless_params());
  RecordingListener listener;
  sim::physics::Simulator sim(world, listener);
  auto& me = place(world, rcss::Side::Left, 2, {-26.5, 3.0}, 0.0);
  auto& them = place(world, rcss::Side::Right, 9, {-20.0, 0.0}, geo::kPi);
  world.play_mode = rcss::PlayMode::PlayOn;
  them.vel = {-0.4, 0.0};
  world.ball.pos = {-20.5, 0.0};
  world.ball.vel = {-0.6, 0.0};
  const auto model = model_for(world);
  beh::BlockBallHolder block("block_ball_holder", model);
  const Eigen::Vector2d goal(-52.5, 0.0);
  for (int cycle = 0; cycle < 60 && world.ball.pos.x() > goal.x() + 16.0; ++cycle) {
    const Eigen::Vector2d to_goal = (goal - world.ball.pos).normalized();
    const Eigen::Vector2d off = me.pos - world.ball.pos;
    const double ahead = off.dot(to_goal);
    const double aside = std::abs(off.x() * to_goal.y() - off.y() * to_goal.x());
    if (ahead > 0.0 && aside < 1.0) {
      return world.ball.pos.x();
    }
    execute(sim, me, block.gen_action(true_state(world, me)));
    // The dribbler, facing our goal: a kick to 1 m ahead when the ball is
    // his to kick and not ahead already, else a full dash.
    const Eigen::Vector2d ball_off = world.ball.pos - them.pos;
    if (ball_off.norm() <= model.kickable_area() && ball_off.x() > -0.6) {
      sim.kick(them, 20.0, 0.0);
    } else {
      sim.dash(them, 100.0, 0.0);
    }
    sim.step();
  }
  return std::nullopt;
}

TEST(SkillsSimTest, ABlockerGetsGoalSideOfADribblerBeforeHeShoots) {
  const auto ball_x = block_a_dribbler();
  ASSERT_TRUE(ball_x.has_value()) << "the dribbler reached 16 m with the blocker not goal-side";
  EXPECT_GT(*ball_x, -52.5 + 16.0);
}

// A robot that lost the ball turns to find it: with the simulator's see
// timing and view cone for each view mode (synch see, as in synchronous
// games, and async), a ball in any direction (every 5°) is in the cone at
// one of the sees of the first revolution of the search.
TEST(SkillsSimTest, TheSearchFindsABallInAnyDirectionInEveryViewMode) {
  using sim::world::ViewWidth;
  for (const bool synch : {true, false}) {
    for (const ViewWidth width : {ViewWidth::Narrow, ViewWidth::Normal, ViewWidth::Wide}) {
      auto world = make_test_world(noiseless_params());
      RecordingListener listener;
      sim::physics::Simulator sim(world, listener);
      const auto model = model_for(world);
      beh::SearchBall search("search_ball", model);
      auto& seeker = place(world, rcss::Side::Left, 5, {0.0, 0.0}, 0.0, false);
      seeker.synch_see = synch;
      seeker.view_width = width;
      const double cone = geo::rad_to_deg(sim::sensors::visible_angle(world.params, seeker));
      // Milliseconds between two sees: synch see counts cycles, async
      // visual ticks of send_step / 4.
      const double interval_ms = synch ? 100.0 * sim::sensors::see_interval(seeker)
                                       : 37.5 * sim::sensors::see_interval(seeker);
      // The body direction after each cycle of the search.
      std::vector<double> bodies = {0.0};
      const int cycles = static_cast<int>(std::ceil(360.0 / search.sweep_step_deg())) + 3;
      for (int cycle = 0; cycle < cycles; ++cycle) {
        controller::State state = true_state(world, seeker);
        state.ball.seen_cycle = -1;
        execute(sim, seeker, search.gen_action(state));
        sim.step();
        bodies.push_back(geo::rad_to_deg(seeker.body));
      }
      int never_seen = 0;
      for (int direction = -180; direction < 180; direction += 5) {
        bool seen = false;
        for (double at = interval_ms; at <= 100.0 * cycles && !seen; at += interval_ms) {
          const double body = bodies[static_cast<std::size_t>(std::floor(at / 100.0))];
          seen = std::fabs(geo::normalize_deg(direction - body)) < cone / 2.0;
        }
        never_seen += seen ? 0 : 1;
      }
      EXPECT_EQ(never_seen, 0) << (synch ? "synch" : "async") << " view " << static_cast<int>(width)
                               << ": " << never_seen << " of 72 directions never in view";
    }
  }
}

}  // namespace
}  // namespace hamr::agent::sequencer
