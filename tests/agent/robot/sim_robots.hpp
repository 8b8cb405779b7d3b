#pragma once

// Whole robots (Robot with its layers) on hamr-sim's simulation core: each
// senses, hears the referee and sees through the simulator's own message
// renderers, decides, and the Simulator executes the commands it sent.

#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include <gtest/gtest.h>

#include "agent/robot/robot.hpp"
#include "rcss/commands/player_command.hpp"
#include "sim/physics/simulator.hpp"
#include "sim/world/world.hpp"
#include "tests/agent/world/sim_messages.hpp"

namespace hamr::agent::robot::testing {

// One decision of `robot`, playing `me` in `world`: its sense_body, the
// referee's `announcements` of this cycle, its see; the commands it sends.
inline std::string decide(Robot& robot, sim::world::World& world, const sim::world::Player& me,
                          const std::vector<std::string>& announcements) {
  robot.absorb(world::testing::sense_body_of(world, me));
  for (const std::string& message : announcements) {
    robot.absorb(world::testing::parse("(hear " + std::to_string(world.time) + " referee " +
                                       message + ")"));
  }
  robot.absorb(world::testing::see_of(world, me));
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
          }
        },
        command);
  }
}

}  // namespace hamr::agent::robot::testing
