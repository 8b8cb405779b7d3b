#include "agent/controller/behaviors/kick_to.hpp"

#include "agent/controller/behaviors/interception.hpp"
#include "agent/controller/behaviors/kick_planner.hpp"
#include "agent/controller/behaviors/situation.hpp"

#include "rcss/geometry/angles.hpp"


namespace hamr::agent::controller::behaviors {

namespace geo = rcss::geometry;

namespace {

constexpr double kIncompleteKick = 0.7;
// Sideways ball speed (per cycle) beyond which a kick is off line.
constexpr double kOffLine = 0.1;
// Aim this far inside the posts.
constexpr double kPostMargin = 0.8;
// Points across the goal mouth a shot may aim at.
constexpr int kShotPoints = 9;
// A shot slower than this is no shot; one not over the line by then neither.
constexpr double kSlowestShot = 1.0;
constexpr int kShotHorizon = 40;

}  // namespace

Vote kick_vote(const BodyModel& model, const State& state, const Eigen::Vector2d& target,
               double end_speed, double utility) {
  if (!model.kickable(state)) {
    return {};
  }
  const Eigen::Vector2d line = target - state.ball.position;
  const double distance = line.norm();
  const Eigen::Vector2d velocity =
      distance > 0.0 ? Eigen::Vector2d(line / distance * model.first_speed(distance, end_speed))
                     : Eigen::Vector2d::Zero();
  const auto plan = KickPlanner(model, state).plan(velocity);
  if (!plan) {
    return {};
  }
  // The kick serves if the ball leaves (after the whole kick sequence) on
  // the line to the target fast enough to roll there, even when the
  // asked-for speed was cut.
  bool serves = distance <= 0.0;
  if (!serves) {
    const Eigen::Vector2d direction = line / distance;
    const double along = plan->final_velocity.dot(direction);
    const double across = (plan->final_velocity - along * direction).norm();
    serves = across < kOffLine && along / (1.0 - model.server().ball_decay) >= distance;
  }
  return body_vote(plan->kick, serves ? utility : kIncompleteKick * utility);
}

void KickTo::set_target(const Eigen::Vector2d& target, double end_speed, double utility) {
  target_ = Target{target, end_speed, utility};
}

std::optional<ShotChoice> KickTo::best_shot(const BodyModel& model, const State& state) {
  if (!model.kickable(state)) {
    return std::nullopt;
  }
  const auto& server = model.server();
  const KickPlanner planner(model, state);
  const Eigen::Vector2d from = state.ball.position;
  const double half = server.goal_width / 2.0 - kPostMargin;
  std::optional<ShotChoice> best;
  // From the centre outwards (0, −1, +1, −2, …), so equal lanes go to the
  // centre.
  const int side_points = kShotPoints / 2;
  for (int i = 0; i < kShotPoints; ++i) {
    const int step = (i + 1) / 2 * (i % 2 == 1 ? -1 : 1);
    const Eigen::Vector2d point(their_goal().x(), half * step / side_points);
    const Eigen::Vector2d line = point - from;
    const double direction = geo::angle_of(line);
    const auto sequence = planner.plan(geo::polar(server.ball_speed_max, direction));
    if (!sequence || sequence->final_velocity.norm() < kSlowestShot) {
      continue;
    }
    const BallPath path(server, from, sequence->final_velocity, kShotHorizon);
    int crossing = -1;
    for (int k = 1; k <= path.horizon(); ++k) {
      if (path.at(k).x() >= their_goal().x()) {
        crossing = k;
        break;
      }
    }
    if (crossing < 0) {
      continue;
    }
    ShotChoice shot;
    shot.point = point;
    shot.speed = sequence->final_velocity.norm();
    shot.steps = sequence->steps;
    shot.clearance = lane_clearance(state, from, point);
    shot.safe = !first_opponent_cycle(server, state, path, crossing - 1, true,
                                      sequence->steps - 1);
    const bool better = !best || (shot.safe && !best->safe) ||
                        (shot.safe == best->safe && shot.clearance > best->clearance);
    if (better) {
      best = shot;
    }
  }
  return best;
}

Vote KickTo::do_gen_action(const State& state) {
  if (target_) {
    return kick_vote(model(), state, target_->point, target_->end_speed, target_->utility);
  }
  const auto shot = best_shot(model(), state);
  if (!shot) {
    return {};
  }
  const double distance = (shot->point - state.ball.position).norm();
  const double utility =
      shot->safe ? 0.97 * (1.0 - ramp(distance, 25.0, 35.0))
                 : 0.85 * ramp(shot->clearance, 0.5, 3.0) * (1.0 - ramp(distance, 18.0, 30.0));
  return kick_vote(model(), state, shot->point, model().server().ball_speed_max, utility);
}

}  // namespace hamr::agent::controller::behaviors
