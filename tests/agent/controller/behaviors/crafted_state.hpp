#pragma once

#include "agent/controller/behaviors/body_model.hpp"
#include "agent/controller/state.hpp"
#include "agent/controller/vote.hpp"

#include <Eigen/Core>
#include <gtest/gtest.h>

#include <variant>

namespace hamr::agent::controller::behaviors::testing {

// The kick rate of the default type for a ball 0.5 m straight ahead:
// 0.115 m beyond the player and ball radii.
inline constexpr double kRateAhead = 0.027 * (1.0 - 0.25 * 0.115 / 0.7);

// The default-type model for the v19 default server parameters.
inline BodyModel default_model() {
  const rcss::params::ServerParams server;
  return BodyModel(server, rcss::params::PlayerType::from_defaults(server));
}

// A play-on state at cycle 100: we are number 7 at `self`, facing
// `body_deg`, at rest with full stamina, the ball at `ball` (seen now) with `ball_velocity`.
inline State crafted_state(const Eigen::Vector2d& self, double body_deg, const Eigen::Vector2d& ball,
                           const Eigen::Vector2d& ball_velocity = Eigen::Vector2d::Zero()) {
  State state;
  state.cycle = 100;
  state.self_unum = 7;
  state.teammates[6].position = self;
  state.teammates[6].seen_cycle = 100;
  state.teammates[6].stamina = 8000.0;
  state.self_body_deg = body_deg;
  state.play_mode = rcss::PlayMode::PlayOn;
  state.ball.position = ball;
  state.ball.velocity = ball_velocity;
  state.ball.seen_cycle = 100;
  return state;
}

// Places opponent `unum` at `at`, seen now.
inline void put_opponent(State& state, int unum, const Eigen::Vector2d& at) {
  state.opponents[static_cast<std::size_t>(unum - 1)].position = at;
  state.opponents[static_cast<std::size_t>(unum - 1)].seen_cycle = state.cycle;
}

// Places team-mate `unum` at `at`, seen now.
inline void put_teammate(State& state, int unum, const Eigen::Vector2d& at) {
  state.teammates[static_cast<std::size_t>(unum - 1)].position = at;
  state.teammates[static_cast<std::size_t>(unum - 1)].seen_cycle = state.cycle;
}

// The body command of `vote` as T; fails the test (returns a default T)
// when it is another command.
template <class T>
T body_as(const Vote& vote) {
  if (!vote.action.body || !std::holds_alternative<T>(*vote.action.body)) {
    ADD_FAILURE() << "body command is not the expected type";
    return T{};
  }
  return std::get<T>(*vote.action.body);
}

}  // namespace hamr::agent::controller::behaviors::testing
