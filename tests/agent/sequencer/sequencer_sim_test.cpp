#include "agent/sequencer/sequencer.hpp"

#include "agent/deliberator/deliberator.hpp"

#include <gtest/gtest.h>

#include "rcss/geometry/angles.hpp"
#include "sim/physics/simulator.hpp"
#include "tests/sim/physics/sim_fixture.hpp"

#include <variant>

// The Sequencer and its behaviors in closed loop with hamr-sim's simulation
// core: the robot reads the true state of a crafted sim World (as a perfect
// world model would give it), its vote's commands are executed by the
// Simulator, and the outcome is checked against the model's promises.

namespace hamr::agent::sequencer {
namespace {

namespace geo = rcss::geometry;
using controller::State;
using sim::testing::make_test_world;
using sim::testing::noiseless_params;
using sim::testing::place;
using sim::testing::RecordingListener;

// What a perfect world model would tell left player `me` (the left team's
// frame is the global one).
State true_state(const sim::world::World& world, const sim::world::Player& me) {
  State state;
  state.cycle = world.time;
  state.self_unum = me.unum;
  state.side = me.side;
  state.self_goalie = me.goalie;
  state.play_mode = world.play_mode;
  state.self_body_deg = geo::rad_to_deg(me.body);
  state.self_neck_deg = geo::rad_to_deg(me.neck);
  state.self_velocity = me.vel;
  state.self_effort = me.effort;
  for (const auto& player : world.players) {
    if (!player.connected) {
      continue;
    }
    auto& team = player.side == me.side ? state.teammates : state.opponents;
    auto& estimate = team[static_cast<std::size_t>(player.unum - 1)];
    estimate.position = player.pos;
    estimate.velocity = player.vel;
    estimate.seen_cycle = world.time;
    estimate.stamina = player.stamina;
  }
  state.ball.position = world.ball.pos;
  state.ball.velocity = world.ball.vel;
  state.ball.seen_cycle = world.time;
  state.high_level.situation = world.play_mode == rcss::PlayMode::FreeKickL
                                   ? world::PlaySituation::FreeKickUs
                                   : world::PlaySituation::PlayOn;
  state.high_level.possession = world::Possession::Us;
  state.high_level.fastest_teammate = me.unum;
  return state;
}

// Executes the body command of `vote` for `player`.
void execute(sim::physics::Simulator& sim, sim::world::Player& player, const controller::Vote& vote) {
  if (!vote.action.body) {
    return;
  }
  std::visit(
      [&](const auto& command) {
        using T = std::decay_t<decltype(command)>;
        if constexpr (std::is_same_v<T, rcss::commands::Dash>) {
          sim.dash(player, command.power, command.direction.value_or(0.0));
        } else if constexpr (std::is_same_v<T, rcss::commands::Turn>) {
          sim.turn(player, command.moment);
        } else if constexpr (std::is_same_v<T, rcss::commands::Kick>) {
          sim.kick(player, command.power, command.direction);
        } else if constexpr (std::is_same_v<T, rcss::commands::Catch>) {
          sim.catch_ball(player, command.direction);
        }
      },
      *vote.action.body);
}

controller::behaviors::BodyModel model_for(const sim::world::World& world) {
  return controller::behaviors::BodyModel(world.params, world.player_types.front());
}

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

}  // namespace
}  // namespace hamr::agent::sequencer
