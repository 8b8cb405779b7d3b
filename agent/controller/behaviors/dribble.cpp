#include "agent/controller/behaviors/dribble.hpp"

#include "agent/controller/behaviors/interception.hpp"
#include "agent/controller/behaviors/kick_to.hpp"
#include "agent/controller/behaviors/situation.hpp"
#include "rcss/geometry/angles.hpp"
#include "rcss/geometry/field.hpp"

#include <array>
#include <cmath>
#include <utility>

namespace hamr::agent::controller::behaviors {

namespace geo = rcss::geometry;

namespace {

constexpr double kLane = 8.0;
constexpr double kEndSpeed = 0.5;
constexpr std::array<double, 7> kOffsets = {0.0, -30.0, 30.0, -60.0, 60.0, -90.0, 90.0};
constexpr std::array<double, 3> kSpeeds = {0.6, 0.85, 1.1};
// We count on the ball this far inside our kickable area.
constexpr double kReachMargin = 0.2;
constexpr int kDribbleHorizon = 15;
// An opponent this many cycles after us is still too close.
constexpr int kSafety = 1;
// A safe dribble that gains less ground than this only keeps the ball: it
// rates below a pass (a team that kept the ball by dribbling sideways
// stopped attacking).
constexpr double kLeastGain = 1.0;
constexpr double kKeepingUtility = 0.3;

}  // namespace

Dribble::Dribble(std::string name, const BodyModel& model, double length)
    : SoccerBehavior(std::move(name), model), length_(length) {}

std::optional<Dribble::Plan> Dribble::safe_plan(const State& state) const {
  if (!model().kickable(state)) {
    return std::nullopt;
  }
  const auto& server = model().server();
  const Eigen::Vector2d from = state.ball.position;
  const double goal_dir = geo::angle_of(their_goal() - from);
  // Ourselves after the kick's cycle: drifted, body unchanged.
  Chaser self;
  self.position = state.self().position + state.self_velocity;
  self.velocity = state.self_velocity * model().type().player_decay;
  self.body_deg = state.self_body_deg;
  self.type = model().type();
  self.reach = model().kickable_area() - kReachMargin;
  std::optional<Plan> best;
  for (const double offset : kOffsets) {
    const double dir = goal_dir + geo::deg_to_rad(offset);
    for (const double speed : kSpeeds) {
      const auto kick = model().kick_for_velocity(state, geo::polar(speed, dir));
      if (!kick || !kick->reaches) {
        continue;
      }
      const Eigen::Vector2d velocity = kick->ball_velocity;
      // A ball kicked through our own body would bounce off it.
      if ((from + velocity - self.position).norm() <
          model().type().player_size + server.ball_size + 0.1) {
        continue;
      }
      const BallPath moved(server, from + velocity, velocity * server.ball_decay, kDribbleHorizon);
      const auto ours = first_reach_cycle(server, self, moved);
      if (!ours || !geo::in_pitch(moved.at(*ours), -1.0)) {
        continue;
      }
      if (first_opponent_cycle(server, state, moved, *ours + kSafety, false, 1)) {
        continue;
      }
      const double gain = (their_goal() - from).norm() - (their_goal() - moved.at(*ours)).norm();
      if (!best || gain > best->gain) {
        best = Plan{velocity, *ours, gain};
      }
    }
  }
  return best;
}

Vote Dribble::do_gen_action(const State& state) {
  if (!model().kickable(state)) {
    return {};
  }
  if (const auto plan = safe_plan(state)) {
    if (const auto kick = model().kick_for_velocity(state, plan->velocity)) {
      return body_vote(kick->kick, plan->gain >= kLeastGain
                                       ? 0.45 + 0.25 * ramp(plan->gain, kLeastGain, 5.0)
                                       : kKeepingUtility);
    }
  }
  const Eigen::Vector2d from = state.ball.position;
  const double goal_dir = geo::angle_of(their_goal() - from);
  double best_utility = 0.0;
  Eigen::Vector2d best_target = from;
  for (const double offset : {0.0, -30.0, 30.0, -60.0, 60.0}) {
    const double dir = goal_dir + geo::deg_to_rad(offset);
    const Eigen::Vector2d target = from + geo::polar(length_, dir);
    if (!geo::in_pitch(target, -1.0)) {
      continue;
    }
    const double lane = lane_clearance(state, from, from + geo::polar(kLane, dir));
    const double utility = 0.5 * (0.35 + 0.35 * ramp(lane, 1.0, 5.0) - 0.05 * std::fabs(offset) / 30.0);
    if (utility > best_utility) {
      best_utility = utility;
      best_target = target;
    }
  }
  if (best_utility <= 0.0) {
    return {};
  }
  return kick_vote(model(), state, best_target, kEndSpeed, best_utility);
}

}  // namespace hamr::agent::controller::behaviors
