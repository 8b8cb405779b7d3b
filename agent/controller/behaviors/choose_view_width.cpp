#include "agent/controller/behaviors/choose_view_width.hpp"

#include "agent/controller/behaviors/situation.hpp"

#include <algorithm>

namespace hamr::agent::controller::behaviors {

namespace {

using rcss::commands::ViewWidth;

constexpr double kNarrowWithin = 20.0;
constexpr double kWideBeyond = 40.0;
// A ball this far off with nobody this near it can do with the normal view.
constexpr double kQuietBall = 10.0;
constexpr double kQuietRadius = 5.0;
// Cycles of the ball's path looked ahead at most.
constexpr int kLookAhead = 30;

}  // namespace

ViewWidth ChooseViewWidth::wanted(const State& state) const {
  if (!state.ball.known() || state.play_mode == rcss::PlayMode::BeforeKickOff) {
    return ViewWidth::Wide;
  }
  const auto& hl = state.high_level;
  const int reach = std::min({hl.self_cycles, hl.teammate_cycles, hl.opponent_cycles, kLookAhead});
  const Eigen::Vector2d ball = model().ball_after(state, reach);
  const double distance = (ball - state.self().position).norm();
  if (distance > kWideBeyond) {
    return ViewWidth::Wide;
  }
  if (distance > kNarrowWithin) {
    return ViewWidth::Normal;
  }
  double nearest_mate = kQuietRadius;
  for (int unum = 1; unum <= State::kTeamSize; ++unum) {
    const auto& mate = state.teammates[static_cast<std::size_t>(unum - 1)];
    if (unum != state.self_unum && mate.known()) {
      nearest_mate = std::min(nearest_mate, (mate.position - state.ball.position).norm());
    }
  }
  const bool quiet = nearest_mate >= kQuietRadius &&
                     nearest_opponent(state, state.ball.position) >= kQuietRadius;
  if (quiet && distance > kQuietBall &&
      (state.ball.position - state.self().position).norm() > kQuietBall) {
    return ViewWidth::Normal;
  }
  return ViewWidth::Narrow;
}

Vote ChooseViewWidth::do_gen_action(const State& state) {
  const ViewWidth width = wanted(state);
  if (width == state.view_width) {
    return {};
  }
  Vote vote;
  vote.action.view = rcss::commands::ChangeView{width, std::nullopt};
  vote.utility = 0.5;
  return vote;
}

}  // namespace hamr::agent::controller::behaviors
