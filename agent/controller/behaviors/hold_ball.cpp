#include "agent/controller/behaviors/hold_ball.hpp"

#include "agent/controller/behaviors/situation.hpp"
#include "rcss/geometry/angles.hpp"
#include "rcss/geometry/field.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace hamr::agent::controller::behaviors {

namespace geo = rcss::geometry;

namespace {

// A field player holds only with an opponent this close to the ball.
constexpr double kHoldPressure = 4.0;
// Opponents farther than this from the ball cannot reach it next cycle.
constexpr double kHoldConsidered = 6.0;
constexpr std::array<double, 3> kHoldRingShares = {0.45, 0.65, 0.85};
constexpr int kHoldDirections = 16;
// The ball is kept this far clear of our body (the server pushes an
// overlapping ball out).
constexpr double kHoldBodyClearance = 0.1;
constexpr double kHoldUtility = 0.28;

}  // namespace

std::optional<HoldBall::Keep> HoldBall::keep_spot(const State& state) const {
  if (!model().kickable(state)) {
    return std::nullopt;
  }
  const auto& server = model().server();
  const auto& type = model().type();
  const auto other = rcss::params::PlayerType::from_defaults(server);
  const double their_reach =
      other.kickable_area(server) +
      std::min(server.max_dash_power * other.dash_power_rate * other.effort_max,
               server.player_accel_max);
  const Eigen::Vector2d self_next = state.self().position + state.self_velocity;
  const double touching = type.player_size + server.ball_size + kHoldBodyClearance;
  std::optional<Keep> best;
  for (const double share : kHoldRingShares) {
    const double radius = share * model().kickable_area();
    if (radius <= touching) {
      continue;
    }
    for (int i = 0; i < kHoldDirections; ++i) {
      const Eigen::Vector2d spot =
          self_next + geo::polar(radius, geo::kTwoPi * i / kHoldDirections);
      if (!geo::in_pitch(spot, -0.5)) {
        continue;
      }
      const auto kick = model().kick_for_velocity(state, spot - state.ball.position);
      if (!kick || !kick->reaches) {
        continue;
      }
      double margin = kHoldConsidered;
      for (const auto& opponent : state.opponents) {
        if (!opponent.known() || (opponent.position - state.ball.position).norm() > kHoldConsidered) {
          continue;
        }
        const Eigen::Vector2d next = opponent.position + opponent.velocity;
        margin = std::min(margin, (spot - next).norm() - their_reach);
      }
      if (margin > 0.0 && (!best || margin > best->margin)) {
        best = Keep{spot, margin};
      }
    }
  }
  return best;
}

Vote HoldBall::do_gen_action(const State& state) {
  if (!state.self_goalie) {
    if (state.play_mode != rcss::PlayMode::PlayOn || !model().kickable(state) ||
        nearest_opponent(state, state.ball.position) > kHoldPressure) {
      return {};
    }
    const auto keep = keep_spot(state);
    if (!keep) {
      return {};
    }
    const auto kick = model().kick_for_velocity(state, keep->spot - state.ball.position);
    return body_vote(kick->kick, kHoldUtility);
  }
  const bool our_free_kick = (state.play_mode == rcss::PlayMode::FreeKickL ||
                              state.play_mode == rcss::PlayMode::FreeKickR) &&
                             mode_owner(state) == ModeOwner::Us;
  if (!our_free_kick || !model().kickable(state) || std::fabs(state.self_body_deg) <= 10.0) {
    return {};
  }
  return body_vote(rcss::commands::Turn{model().turn_moment(state, -state.self_body_deg)}, 0.5);
}

}  // namespace hamr::agent::controller::behaviors
