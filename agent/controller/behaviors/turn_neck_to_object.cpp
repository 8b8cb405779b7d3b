#include "agent/controller/behaviors/turn_neck_to_object.hpp"

#include "rcss/geometry/angles.hpp"

#include <algorithm>
#include <cmath>

namespace hamr::agent::controller::behaviors {

namespace {

constexpr double kUtility = 0.5;
constexpr double kDeadBandDeg = 1.0;

}  // namespace

std::optional<rcss::commands::TurnNeck> TurnNeckToObject::neck_command(const State& state,
                                                                      double body_turn_deg) const {
  if (!point_ && !state.ball.known()) {
    return std::nullopt;
  }
  const auto& server = model().server();
  const Eigen::Vector2d point = point_ ? *point_ : state.ball.position;
  const double relative = rcss::geometry::normalize_deg(model().relative_angle(state, point) - body_turn_deg);
  const double neck = std::clamp(relative, server.minneckang, server.maxneckang);
  const double moment =
      std::clamp(neck - state.self_neck_deg, server.minneckmoment, server.maxneckmoment);
  if (std::fabs(moment) < kDeadBandDeg) {
    return std::nullopt;
  }
  return rcss::commands::TurnNeck{moment};
}

Vote TurnNeckToObject::do_gen_action(const State& state) {
  const auto neck = neck_command(state, 0.0);
  if (!neck) {
    return {};
  }
  Vote vote;
  vote.action.neck = *neck;
  vote.utility = kUtility;
  return vote;
}

}  // namespace hamr::agent::controller::behaviors
