#include "agent/controller/behaviors/defend_goal_line.hpp"

#include "agent/controller/behaviors/goalie_reach.hpp"
#include "agent/controller/behaviors/situation.hpp"
#include "rcss/geometry/angles.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace hamr::agent::controller::behaviors {

namespace geo = rcss::geometry;

namespace {

// The deepest the goalie stands: this share of the ball's distance out from
// the goal centre, between these bounds (metres), at least kLeastOut in
// front of the goal line.
constexpr double kOutShare = 0.25;
constexpr double kLeastOut = 1.0;
constexpr double kMostDeep = 6.0;
// The furthest it advances to narrow the angle: this far from the goal
// centre, at most half the ball's distance, and never nearer the ball than
// kLeastToBall (a shooter would walk round it).
constexpr double kMostOut = 7.0;
constexpr double kMostOutShare = 0.5;
constexpr double kLeastToBall = 3.0;
// Depths tried on each line, and the lines: the bisector and kSpotLines
// aimed evenly across ±kSpotLineSpread of the mouth.
constexpr double kSpotDepthStep = 0.5;
constexpr int kSpotLines = 7;
constexpr double kSpotLineSpread = 4.5;
// Beyond this from our goal no one shoots (HELIOS base tries within 30 m):
// the goalie keeps the deepest point of the bisector.
constexpr double kShotRange = 35.0;
// Shots are aimed this far inside the posts (HELIOS base aims 0.6–1.5 m in).
constexpr double kShotPostInset = 0.6;
// The goalie plans to have the ball this far inside its catch reach.
constexpr double kSpotCatchMargin = 0.1;
// The shots a spot is rated against: this many targets evenly across the
// mouth between the two 0.6 m inside the posts, at each of shot_speeds();
// each followed for at most kSpotShotHorizon cycles.
constexpr int kSpotShotTargets = 9;
constexpr int kSpotShotHorizon = 30;
// The ball it guards is where it will be when an opponent can first play
// it, looking at most this many cycles ahead.
constexpr int kGuardLookAhead = 5;
// At its spot the goalie stands side-on to the ball, within this angle,
// so that a shot to either side needs no turn (a forward or a back dash).
constexpr double kStanceSlack = 20.0;
// The stance keeps the ball this far off the body: nearly side-on, so the
// post lines are a forward or a back dash away, and the ball in front of
// the catch's ±90° directions.
constexpr double kStanceOff = 60.0;
// Nearer its spot than this, the goalie steps there without turning.
constexpr double kSideStepDistance = 2.0;
constexpr double kSpotTolerance = 0.5;

}  // namespace

Eigen::Vector2d DefendGoalLine::guarded_ball(const State& state) const {
  const int cycles = std::clamp(state.high_level.opponent_cycles, 0, kGuardLookAhead);
  return model().ball_after(state, cycles);
}

double DefendGoalLine::shot_gap(const Eigen::Vector2d& ball, const Eigen::Vector2d& goalie,
                                const Eigen::Vector2d& target, double speed) const {
  const auto& server = model().server();
  const GoalieReach reach(model());
  const double catch_reach = reach.catch_reach() - kSpotCatchMargin;
  const Eigen::Vector2d line = target - ball;
  const double length = line.norm();
  if (length < 1e-6) {
    return 0.0;
  }
  const Eigen::Vector2d along = line / length;
  // The goalie's dash square to the line, on the back side of its side-on
  // stance (the worse side): the foot of the perpendicular is `off` off the
  // body's axis, so the dash is 180° − off off the body.
  const Eigen::Vector2d foot = ball + along * std::max(0.0, (goalie - ball).dot(along));
  const double to_ball = geo::rad_to_deg(geo::angle_of(ball - goalie));
  const double to_foot =
      (foot - goalie).norm() < 1e-9 ? to_ball + 90.0 : geo::rad_to_deg(geo::angle_of(foot - goalie));
  const double off = std::fabs(std::fabs(geo::normalize_deg(to_foot - to_ball)) - 90.0);
  const double rate = reach.dash_rate(180.0 - off);
  const auto& type = model().type();
  const double accel = server.max_dash_power * type.dash_power_rate * type.effort_max * rate;
  double best = 1e9;
  double travelled = 0.0;
  // The goalie sees the kick a cycle late: it has dashed cycle − 1 times
  // (run, as GoalieReach::dash_distance) when the ball has moved `cycle`.
  double run = 0.0;
  double run_speed = 0.0;
  for (int cycle = 1; cycle <= kSpotShotHorizon; ++cycle) {
    travelled += speed;
    speed *= server.ball_decay;
    if (travelled > length) {
      break;
    }
    const Eigen::Vector2d at = ball + along * travelled;
    best = std::min(best, (at - goalie).norm() - catch_reach - run);
    run_speed = std::min(run_speed + accel, type.player_speed_max);
    run += run_speed;
    run_speed *= type.player_decay;
  }
  return best;
}

DefendGoalLine::Coverage DefendGoalLine::coverage(const Eigen::Vector2d& ball,
                                                  const Eigen::Vector2d& goalie) const {
  const double post = model().server().goal_width / 2.0 - kShotPostInset;
  Coverage result;
  for (const double speed : shot_speeds()) {
    for (int i = 0; i < kSpotShotTargets; ++i) {
      const Eigen::Vector2d target(our_goal().x(), -post + 2.0 * post * i / (kSpotShotTargets - 1));
      const double gap = shot_gap(ball, goalie, target, speed);
      result.worst = std::max(result.worst, gap);
      if (gap <= 0.0) {
        ++result.covered;
      } else {
        result.shortfall += gap;
      }
    }
  }
  return result;
}

bool DefendGoalLine::Coverage::better_than(const Coverage& other) const {
  const double mine = std::max(worst, 0.0);
  const double theirs = std::max(other.worst, 0.0);
  if (mine < theirs - 1e-9 || mine > theirs + 1e-9) {
    return mine < theirs;
  }
  if (covered != other.covered) {
    return covered > other.covered;
  }
  return shortfall < other.shortfall - 1e-9;
}

std::array<double, 3> DefendGoalLine::shot_speeds() const {
  const double fastest = model().server().ball_speed_max;
  return {fastest, fastest - 0.5, fastest - 1.0};
}

Eigen::Vector2d DefendGoalLine::spot(const State& state) const {
  const auto& server = model().server();
  const Eigen::Vector2d goal = our_goal();
  const Eigen::Vector2d ball = guarded_ball(state);
  const double half = server.goal_width / 2.0 - 0.5;
  const auto keep_in_mouth = [&](Eigen::Vector2d at) {
    at.x() = std::max(at.x(), goal.x() + kLeastOut);
    at.y() = std::clamp(at.y(), -half, half);
    return at;
  };
  const double post = server.goal_width / 2.0 - kShotPostInset;
  const Eigen::Vector2d to_near = Eigen::Vector2d(goal.x(), post) - ball;
  const Eigen::Vector2d to_far = Eigen::Vector2d(goal.x(), -post) - ball;
  if (ball.x() < goal.x() + kLeastOut || to_near.norm() < 1e-6 || to_far.norm() < 1e-6) {
    return keep_in_mouth({goal.x() + kLeastOut, ball.y()});
  }
  const Eigen::Vector2d bisector = (to_near.normalized() + to_far.normalized()).normalized();
  if (bisector.x() > -1e-6) {
    return keep_in_mouth({goal.x() + kLeastOut, ball.y()});
  }
  const double distance = (ball - goal).norm();
  const double deep_out = std::clamp(kOutShare * distance, kLeastOut, kMostDeep);
  // The point `out` from the goal centre on the line from the ball along
  // `direction`, nearest the ball; nothing when the line misses that circle.
  const auto point_at = [&](const Eigen::Vector2d& direction, double out) -> std::optional<Eigen::Vector2d> {
    const Eigen::Vector2d from_goal = ball - goal;
    const double along = direction.dot(from_goal);
    const double discriminant = along * along - from_goal.squaredNorm() + out * out;
    if (discriminant < 0.0) {
      return std::nullopt;
    }
    const double s = -along - std::sqrt(discriminant);
    if (s < kLeastToBall) {
      return std::nullopt;
    }
    return keep_in_mouth(ball + direction * s);
  };
  const Eigen::Vector2d deepest = point_at(bisector, deep_out).value_or(keep_in_mouth(ball + bisector * kLeastToBall));
  if (distance > kShotRange) {
    return deepest;
  }
  // The lines tried: the bisector first, then lines into the mouth; on each
  // the depths from deep_out outwards. The point whose worst shot falls
  // least short wins (a shooter picks the open one), then the one covering
  // the most shots, then the smallest shortfall, then the first tried.
  std::array<Eigen::Vector2d, 1 + kSpotLines> lines;
  lines[0] = bisector;
  for (int i = 0; i < kSpotLines; ++i) {
    const double aim = -kSpotLineSpread + 2.0 * kSpotLineSpread * i / (kSpotLines - 1);
    lines[static_cast<std::size_t>(i) + 1] = (Eigen::Vector2d(goal.x(), aim) - ball).normalized();
  }
  const double most_out = std::max(deep_out, std::min(kMostOut, kMostOutShare * distance));
  Coverage best_coverage = coverage(ball, deepest);
  Eigen::Vector2d best = deepest;
  for (const Eigen::Vector2d& direction : lines) {
    if (direction.x() > -1e-6) {
      continue;
    }
    for (double out = deep_out; out <= most_out + 1e-9; out += kSpotDepthStep) {
      const auto at = point_at(direction, out);
      if (!at) {
        break;
      }
      const Coverage here = coverage(ball, *at);
      if (here.better_than(best_coverage)) {
        best_coverage = here;
        best = *at;
      }
    }
  }
  return best;
}

double DefendGoalLine::stance_deg(const State& state) const {
  const double to_ball =
      geo::rad_to_deg(geo::angle_of(state.ball.position - state.self().position));
  // Of the two directions kStanceOff off the ball, the one nearer the body.
  const double left = geo::normalize_deg(to_ball + kStanceOff);
  const double right = geo::normalize_deg(to_ball - kStanceOff);
  return std::fabs(geo::normalize_deg(left - state.self_body_deg)) <=
                 std::fabs(geo::normalize_deg(right - state.self_body_deg))
             ? left
             : right;
}

Vote DefendGoalLine::do_gen_action(const State& state) {
  if (!state.self_goalie || !state.ball.known()) {
    return {};
  }
  const Eigen::Vector2d target = spot(state);
  const double distance = (target - state.self().position).norm();
  if (distance > kSpotTolerance) {
    if (distance <= kSideStepDistance) {
      // A short step in any direction keeps the stance.
      return body_vote(GoalieReach(model()).dash_at(state, target), 0.45);
    }
    if (auto command = model().go_to(state, target, kSpotTolerance, model().server().max_dash_power)) {
      return body_vote(*command, 0.45);
    }
  }
  const double stance = stance_deg(state);
  const double off = geo::normalize_deg(stance - state.self_body_deg);
  if (std::fabs(off) <= kStanceSlack) {
    return {};
  }
  return body_vote(rcss::commands::Turn{model().turn_moment(state, off)}, 0.45);
}

}  // namespace hamr::agent::controller::behaviors
