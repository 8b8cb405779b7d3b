#include "agent/controller/behaviors/scan_field.hpp"

#include "rcss/commands/view_mode.hpp"
#include "rcss/geometry/angles.hpp"

#include <algorithm>
#include <cmath>

namespace hamr::agent::controller::behaviors {

namespace geo = rcss::geometry;

namespace {

// The ball is felt (reported whichever way we look) this much inside
// visible_distance.
constexpr double kFeltMargin = 0.5;
constexpr double kNeckStepDeg = 30.0;
constexpr int kMaxAge = 20;
constexpr double kConsidered = 40.0;
constexpr double kDeadBandDeg = 5.0;
constexpr double kUtility = 0.55;

}  // namespace

std::optional<double> ScanField::wanted_neck(const State& state) const {
  const auto& server = model().server();
  const Eigen::Vector2d self = state.self().position;
  if (!state.ball.known() ||
      (state.ball.position - self).norm() > server.visible_distance - kFeltMargin) {
    return std::nullopt;
  }
  const double half_cone =
      rcss::commands::synch_see_view_angle(server.visible_angle, state.view_width) / 2.0;
  std::optional<double> best;
  int best_score = 0;
  for (double neck = server.minneckang; neck <= server.maxneckang + 1e-9; neck += kNeckStepDeg) {
    int score = 0;
    const auto add = [&](const world::PlayerEstimate& player) {
      const Eigen::Vector2d to = player.position - self;
      if (!player.known() || to.norm() > kConsidered || to.norm() < 1e-6) {
        return;
      }
      const double relative =
          geo::normalize_deg(geo::rad_to_deg(geo::angle_of(to)) - state.self_body_deg - neck);
      if (std::fabs(relative) < half_cone) {
        score += std::min(state.cycle - player.seen_cycle, kMaxAge);
      }
    };
    for (int unum = 1; unum <= State::kTeamSize; ++unum) {
      if (unum != state.self_unum) {
        add(state.teammates[static_cast<std::size_t>(unum - 1)]);
      }
      add(state.opponents[static_cast<std::size_t>(unum - 1)]);
    }
    if (score > best_score) {
      best_score = score;
      best = neck;
    }
  }
  return best;
}

Vote ScanField::do_gen_action(const State& state) {
  const auto neck = wanted_neck(state);
  if (!neck || std::fabs(*neck - state.self_neck_deg) < kDeadBandDeg) {
    return {};
  }
  const auto& server = model().server();
  Vote vote;
  vote.action.neck = rcss::commands::TurnNeck{
      std::clamp(*neck - state.self_neck_deg, server.minneckmoment, server.maxneckmoment)};
  vote.utility = kUtility;
  return vote;
}

}  // namespace hamr::agent::controller::behaviors
