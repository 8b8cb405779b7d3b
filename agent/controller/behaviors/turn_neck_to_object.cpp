#include "agent/controller/behaviors/turn_neck_to_object.hpp"

#include <algorithm>
#include <cmath>

namespace hamr::agent::controller::behaviors {

namespace {

constexpr double kUtility = 0.5;
constexpr double kDeadBandDeg = 1.0;

}  // namespace

Vote TurnNeckToObject::do_gen_action(const State& state) {
  if (!point_ && !state.ball.known()) {
    return {};
  }
  const auto& server = model().server();
  const Eigen::Vector2d point = point_ ? *point_ : state.ball.position;
  const double neck =
      std::clamp(model().relative_angle(state, point), server.minneckang, server.maxneckang);
  const double moment =
      std::clamp(neck - state.self_neck_deg, server.minneckmoment, server.maxneckmoment);
  if (std::fabs(moment) < kDeadBandDeg) {
    return {};
  }
  Vote vote;
  vote.action.neck = rcss::commands::TurnNeck{moment};
  vote.utility = kUtility;
  return vote;
}

}  // namespace hamr::agent::controller::behaviors
