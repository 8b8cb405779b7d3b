#pragma once

// Whole robots (Robot with its layers) on hamr-sim's simulation core: each
// senses, hears the referee and sees through the simulator's own message
// renderers, decides, and the Simulator executes the commands it sent.

#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include <gtest/gtest.h>

#include "agent/robot/hamr_layers.hpp"
#include "agent/robot/robot.hpp"
#include "rcss/commands/player_command.hpp"
#include "rcss/geometry/angles.hpp"
#include "sim/physics/simulator.hpp"
#include "sim/sensors/see_schedule.hpp"
#include "sim/world/world.hpp"
#include "tests/agent/world/sim_messages.hpp"
#include "tests/sim/physics/sim_fixture.hpp"

namespace hamr::agent::robot::testing {

// One decision of `robot`, playing `me` in `world`: its sense_body, the
// referee's `announcements` of this cycle, its see unless `see` is false;
// the commands it sends.
inline std::string decide(Robot& robot, sim::world::World& world, const sim::world::Player& me,
                          const std::vector<std::string>& announcements, bool see = true) {
  robot.absorb(world::testing::sense_body_of(world, me));
  for (const std::string& message : announcements) {
    robot.absorb(world::testing::parse("(hear " + std::to_string(world.time) + " referee " +
                                       message + ")"));
  }
  if (see) {
    robot.absorb(world::testing::see_of(world, me));
  }
  return robot.decide().commands;
}

// Executes the player commands of `text` (a robot's datagram) for `me`.
inline void execute(sim::physics::Simulator& sim, sim::world::Player& me, const std::string& text) {
  if (text.empty()) {
    return;
  }
  const rcss::commands::PlayerCommandParse parsed = rcss::commands::parse_player_commands(text);
  ASSERT_FALSE(parsed.error) << text;
  for (const rcss::commands::PlayerCommand& command : parsed.commands) {
    std::visit(
        [&](const auto& c) {
          using T = std::decay_t<decltype(c)>;
          namespace cmd = rcss::commands;
          if constexpr (std::is_same_v<T, cmd::Dash>) {
            sim.dash(me, c.power, c.direction.value_or(0.0));
          } else if constexpr (std::is_same_v<T, cmd::Turn>) {
            sim.turn(me, c.moment);
          } else if constexpr (std::is_same_v<T, cmd::TurnNeck>) {
            sim.turn_neck(me, c.moment);
          } else if constexpr (std::is_same_v<T, cmd::Kick>) {
            sim.kick(me, c.power, c.direction);
          } else if constexpr (std::is_same_v<T, cmd::Catch>) {
            sim.catch_ball(me, c.direction);
          } else if constexpr (std::is_same_v<T, cmd::Move>) {
            sim.move(me, c.x, c.y);
          } else if constexpr (std::is_same_v<T, cmd::Tackle>) {
            sim.tackle(me, c.direction, c.foul.value_or(false));
          } else if constexpr (std::is_same_v<T, cmd::ChangeView>) {
            const auto width = c.width == rcss::commands::ViewWidth::Narrow
                                   ? sim::world::ViewWidth::Narrow
                               : c.width == rcss::commands::ViewWidth::Wide
                                   ? sim::world::ViewWidth::Wide
                                   : sim::world::ViewWidth::Normal;
            sim.change_view(me, width);
          }
        },
        command);
  }
}

// A HAMR robot of `world`'s left team's name (its goalie when `unum` is 1)
// that connected as `side`/`unum` in the world's play mode.
inline std::unique_ptr<Robot> hamr_robot(const sim::world::World& world, rcss::Side side, int unum,
                                         telemetry::Telemetry& telemetry) {
  RobotConfig config;
  config.team = world.team(rcss::Side::Left).name;
  config.goalie = unum == 1;
  auto robot = std::make_unique<Robot>(
      config, std::make_unique<HamrLayers>(world.params, world.player_types.front()), telemetry);
  robot->absorb(world::testing::parse(std::string("(init ") + rcss::side_char(side) + " " +
                                      std::to_string(unum) + " " +
                                      std::string(rcss::to_string(world.play_mode)) + ")"));
  return robot;
}

// Left-team HAMR robots on a Simulator: each cycle every robot senses,
// hears the referee and, when the server's see schedule says so (synch see:
// every 1, 2 or 3 cycles by its view width), sees; its commands are
// executed, then the world steps.
class RobotsOnSim {
 public:
  RobotsOnSim(sim::world::World world, const std::vector<int>& robots)
      : world_(std::move(world)), sim_(world_, listener_), unums_(robots) {
    for (const int unum : unums_) {
      // A v18+ client: the server puts it in synch-see mode.
      world_.player(rcss::Side::Left, unum).synch_see = true;
      robots_.push_back(hamr_robot(world_, rcss::Side::Left, unum, telemetry_));
    }
  }

  // One cycle; what the referee said in it.
  std::vector<std::string> cycle() {
    const std::vector<std::string> heard = std::move(listener_.messages);
    listener_.messages.clear();
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      sim::world::Player& me = world_.player(rcss::Side::Left, unums_[i]);
      const bool see = schedule_.is_see_due(unums_[i] - 1, me);
      sees_[unums_[i]] += see ? 1 : 0;
      execute(sim_, me, decide(*robots_[i], world_, me, heard, see));
    }
    sim_.step();
    return listener_.messages;
  }

  // Plays up to `cycles` cycles; every referee message in order.
  std::vector<std::string> play(int cycles) {
    std::vector<std::string> said;
    for (int c = 0; c < cycles && !::testing::Test::HasFatalFailure(); ++c) {
      for (const std::string& message : cycle()) {
        said.push_back(message);
      }
    }
    return said;
  }

  // The sees robot `unum` has received.
  int sees(int unum) const {
    const auto found = sees_.find(unum);
    return found == sees_.end() ? 0 : found->second;
  }
  sim::physics::Simulator& sim() { return sim_; }
  sim::world::World& world() { return world_; }

 private:
  sim::world::World world_;
  sim::testing::RecordingListener listener_;
  sim::physics::Simulator sim_;
  sim::sensors::SeeSchedule schedule_;
  std::vector<int> unums_;
  std::map<int, int> sees_;
  std::ostringstream telemetry_out_;
  telemetry::Telemetry telemetry_{telemetry_out_, "robots-on-sim"};
  std::vector<std::unique_ptr<Robot>> robots_;
};

// A noiseless world (`make_test_world` with seed 3) in which every see is
// complete (the far lengths beyond the pitch), their goalie in goal, play
// on at cycle 300.
inline sim::world::World noiseless_world() {
  sim::world::World w = sim::testing::make_test_world(sim::testing::noiseless_params(), 1, 3);
  rcss::params::PlayerType& type = w.player_types.front();
  for (double* far : {&type.unum_far_length, &type.unum_too_far_length, &type.ball_vel_far_length,
                      &type.ball_vel_too_far_length, &type.flag_chg_far_length,
                      &type.flag_chg_too_far_length}) {
    *far = 500.0;
  }
  sim::testing::place(w, rcss::Side::Right, 1, {50.0, 0.0}, rcss::geometry::kPi, true);
  w.time = 300;
  w.play_mode = rcss::PlayMode::PlayOn;
  return w;
}

}  // namespace hamr::agent::robot::testing
