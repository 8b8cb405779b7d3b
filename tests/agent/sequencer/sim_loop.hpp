#pragma once

#include "agent/controller/behaviors/body_model.hpp"
#include "agent/controller/state.hpp"
#include "agent/controller/vote.hpp"
#include "rcss/geometry/angles.hpp"
#include "sim/physics/simulator.hpp"
#include "sim/world/world.hpp"

#include <type_traits>
#include <variant>

// Closed-loop helpers shared by the tests that run the agent's behaviors on
// hamr-sim's simulation core: the state a perfect world model would give a
// robot, and the Simulator executing a vote's body command.

namespace hamr::agent::sequencer::testing {

namespace geo = rcss::geometry;
using controller::State;

// What a perfect world model would tell left player `me` (the left team's
// frame is the global one).
inline State true_state(const sim::world::World& world, const sim::world::Player& me) {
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

// Executes the body and neck commands of `vote` for `player`.
inline void execute(sim::physics::Simulator& sim, sim::world::Player& player, const controller::Vote& vote) {
  if (vote.action.neck) {
    sim.turn_neck(player, vote.action.neck->moment);
  }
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
        } else if constexpr (std::is_same_v<T, rcss::commands::Tackle>) {
          sim.tackle(player, command.direction, command.foul.value_or(false));
        } else if constexpr (std::is_same_v<T, rcss::commands::Catch>) {
          sim.catch_ball(player, command.direction);
        }
      },
      *vote.action.body);
}

inline controller::behaviors::BodyModel model_for(const sim::world::World& world) {
  return controller::behaviors::BodyModel(world.params, world.player_types.front());
}

}  // namespace hamr::agent::sequencer::testing
