#include "agent/controller/behaviors/pass.hpp"

#include "agent/controller/behaviors/kick_to.hpp"
#include "agent/controller/behaviors/situation.hpp"
#include "rcss/geometry/field.hpp"

#include <utility>

namespace hamr::agent::controller::behaviors {

namespace {

constexpr double kMaxPass = 35.0;
constexpr double kMinPass = 3.0;

}  // namespace

Pass::Pass(std::string name, const BodyModel& model, double base_utility, double end_speed)
    : SoccerBehavior(std::move(name), model), base_utility_(base_utility), end_speed_(end_speed) {}

std::optional<PassChoice> Pass::choose(const State& state) const {
  if (!state.ball.known()) {
    return std::nullopt;
  }
  const Eigen::Vector2d from = state.ball.position;
  const double offside = offside_line(state);
  std::optional<PassChoice> best;
  for (int unum = 1; unum <= State::kTeamSize; ++unum) {
    const auto& mate = state.teammates[static_cast<std::size_t>(unum - 1)];
    if (unum == state.self_unum || !mate.known() || mate.position.x() > offside) {
      continue;
    }
    const auto point = receive_point(state, mate.position);
    if (!point || !rcss::geometry::in_pitch(*point, -1.0)) {
      continue;
    }
    const double length = (*point - from).norm();
    if (length > kMaxPass || length < kMinPass) {
      continue;
    }
    double utility = base_utility_ + 0.25 * ramp(lane_clearance(state, from, *point), 1.0, 6.0) +
                     0.25 * ramp(point->x() - from.x(), -10.0, 20.0);
    if (nearest_opponent(state, *point) < (mate.position - *point).norm()) {
      utility *= 0.5;
    }
    if (unum == preferred_) {
      utility += 0.1;
    }
    if (!best || utility > best->utility) {
      best = PassChoice{unum, *point, utility};
    }
  }
  return best;
}

Vote Pass::do_gen_action(const State& state) {
  if (!model().kickable(state)) {
    return {};
  }
  const auto choice = choose(state);
  if (!choice) {
    return {};
  }
  return kick_vote(model(), state, choice->point, end_speed_, choice->utility);
}

}  // namespace hamr::agent::controller::behaviors
