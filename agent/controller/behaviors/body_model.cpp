#include "agent/controller/behaviors/body_model.hpp"

#include "agent/controller/behaviors/goalie_reach.hpp"
#include "agent/controller/behaviors/interception.hpp"

#include "rcss/geometry/angles.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace hamr::agent::controller::behaviors {

namespace geo = rcss::geometry;

namespace {

// A turn is needed when the target is off the body by more than this much
// (or than the angle the tolerance circle subtends, whichever is larger).
constexpr double kMaxDashOffDeg = 90.0;
constexpr double kMinTurnDeg = 5.0;
// Stamina kept above the recovery-decrease threshold, as a share of
// stamina_max.
constexpr double kStaminaReserve = 0.1;
// Cycles beyond which a reach estimate stops counting.
constexpr int kReachLimit = 200;
// The chase aims this far inside the kickable area, but never inside this
// share of it.
constexpr double kControlBuffer = 0.1;
constexpr double kMinControlShare = 0.7;
// Turns a chase may make before its dashes.
constexpr int kMaxChaseTurns = 3;
// A dash direction this close to straight ahead is a forward dash.
constexpr double kForwardDashDeg = 0.5;

}  // namespace

BodyModel::BodyModel(rcss::params::ServerParams server, rcss::params::PlayerType type)
    : server_(std::move(server)), type_(std::move(type)) {}

double BodyModel::kickable_area() const { return type_.kickable_area(server_); }

bool BodyModel::kickable(const State& state) const {
  return state.ball.known() && (state.ball.position - state.self().position).norm() <= kickable_area();
}

bool BodyModel::catchable(const State& state) const {
  if (!state.self_goalie || !state.ball.known()) {
    return false;
  }
  const double reach = server_.catchable_area_l * type_.catchable_area_l_stretch;
  return (state.ball.position - state.self().position).norm() <= reach;
}

double BodyModel::relative_angle(const State& state, const Eigen::Vector2d& point) const {
  const double global = geo::rad_to_deg(geo::angle_of(point - state.self().position));
  return geo::normalize_deg(global - state.self_body_deg);
}

double BodyModel::kick_rate(const State& state) const {
  if (!kickable(state)) {
    return 0.0;
  }
  const double dir_diff = std::fabs(relative_angle(state, state.ball.position));
  const double dist_ball = (state.ball.position - state.self().position).norm() - type_.player_size -
                           server_.ball_size;
  return type_.kick_power_rate *
         (1.0 - 0.25 * dir_diff / 180.0 - 0.25 * dist_ball / type_.kickable_margin);
}

std::optional<KickPlan> BodyModel::kick_for_velocity(const State& state,
                                                     const Eigen::Vector2d& velocity) const {
  const double rate = kick_rate(state);
  if (rate <= 0.0) {
    return std::nullopt;
  }
  const Eigen::Vector2d wanted_accel = velocity - state.ball.velocity;
  const double wanted = wanted_accel.norm();
  const double accel = std::min({wanted, server_.ball_accel_max, server_.maxpower * rate});
  const double direction = geo::angle_of(wanted_accel);
  KickPlan plan;
  plan.kick.power = accel / rate;
  plan.kick.direction = geo::normalize_deg(geo::rad_to_deg(direction) - state.self_body_deg);
  plan.ball_velocity = state.ball.velocity + geo::polar(accel, direction);
  if (plan.ball_velocity.norm() > server_.ball_speed_max) {
    plan.ball_velocity *= server_.ball_speed_max / plan.ball_velocity.norm();
  }
  plan.reaches = (plan.ball_velocity - velocity).norm() < 1e-6;
  return plan;
}

double BodyModel::first_speed(double distance, double end_speed) const {
  return std::min(server_.ball_speed_max, distance * (1.0 - server_.ball_decay) + end_speed);
}

double BodyModel::ball_travel(double speed, int cycles) const {
  return speed * (1.0 - std::pow(server_.ball_decay, cycles)) / (1.0 - server_.ball_decay);
}

Eigen::Vector2d BodyModel::ball_after(const State& state, int cycles) const {
  const double speed = state.ball.velocity.norm();
  if (speed <= 0.0) {
    return state.ball.position;
  }
  return state.ball.position + state.ball.velocity / speed * ball_travel(speed, cycles);
}

double BodyModel::turn_moment(const State& state, double degrees) const {
  const double moment = degrees * (1.0 + type_.inertia_moment * state.self_velocity.norm());
  return std::clamp(moment, server_.minmoment, server_.maxmoment);
}

double BodyModel::turn_angle(const State& state, double moment) const {
  return std::clamp(moment, server_.minmoment, server_.maxmoment) /
         (1.0 + type_.inertia_moment * state.self_velocity.norm());
}

double BodyModel::dash_power_for_speed(const State& state, double speed) const {
  const Eigen::Vector2d heading = geo::polar(1.0, geo::deg_to_rad(state.self_body_deg));
  const double forward = state.self_velocity.dot(heading);
  const double effort = state.self_effort > 0.0 ? state.self_effort : type_.effort_max;
  const double power = (speed - forward) / (type_.dash_power_rate * effort);
  return std::clamp(power, server_.min_dash_power, server_.max_dash_power);
}

double BodyModel::sustainable_power(const State& state) const {
  const double threshold = (server_.recover_dec_thr + kStaminaReserve) * server_.stamina_max;
  return state.self().stamina > threshold ? server_.max_dash_power : type_.stamina_inc_max;
}

namespace {

// Cycles a body of `type` needs to cover `distance` from rest after turning
// `turn_deg`, dashing at full power.
int reach_cycles(const rcss::params::ServerParams& server, const rcss::params::PlayerType& type,
                 double speed, double turn_deg, double distance) {
  int cycles = 0;
  double remaining = std::fabs(turn_deg);
  while (remaining > 1e-9 && cycles < kReachLimit) {
    remaining -= server.maxmoment / (1.0 + type.inertia_moment * speed);
    speed *= type.player_decay;
    ++cycles;
  }
  const double accel = server.max_dash_power * type.dash_power_rate * type.effort_max;
  speed = 0.0;
  double covered = 0.0;
  while (covered < distance && cycles < kReachLimit) {
    speed = std::min(speed + accel, type.player_speed_max);
    covered += speed;
    speed *= type.player_decay;
    ++cycles;
  }
  return cycles;
}

// The turn needed before dashing `distance` to a point `angle_deg` off the
// body, when a circle of `radius` around it is the goal.
double needed_turn(double angle_deg, double distance, double radius) {
  if (distance <= 0.0) {
    return 0.0;
  }
  const double slack = geo::rad_to_deg(std::atan2(radius, distance));
  return std::fabs(angle_deg) <= slack ? 0.0 : std::fabs(angle_deg) - slack;
}

}  // namespace

int BodyModel::cycles_to_reach(const State& state, const Eigen::Vector2d& target,
                               double radius) const {
  const double distance = (target - state.self().position).norm() - radius;
  if (distance <= 0.0) {
    return 0;
  }
  const double turn = needed_turn(relative_angle(state, target), distance + radius, radius);
  return reach_cycles(server_, type_, state.self_velocity.norm(), turn, distance);
}

double BodyModel::control_radius() const {
  return std::max(kMinControlShare * kickable_area(), kickable_area() - kControlBuffer);
}

namespace {

// Distance from `point` to the segment from `a` to `b`, and where along it
// (0 at a … |b − a| at b) its nearest point lies.
std::pair<double, double> segment_distance(const Eigen::Vector2d& point, const Eigen::Vector2d& a,
                                           const Eigen::Vector2d& b) {
  const Eigen::Vector2d along = b - a;
  const double length = along.norm();
  if (length < 1e-9) {
    return {(point - a).norm(), 0.0};
  }
  const double at = std::clamp((point - a).dot(along) / length, 0.0, length);
  return {(point - (a + along * (at / length))).norm(), at};
}

// One way of chasing: `turns` turns towards `facing_rad` (each as far as
// maxmoment allows at the speed of that cycle), then full dashes
// `dash_dir_deg` off the body until `cycle`, as the server moves the
// player (acceleration capped at player_accel_max, speed at
// player_speed_max, decay player_decay). Where the player ends up.
Eigen::Vector2d run_chase(const rcss::params::ServerParams& server,
                          const rcss::params::PlayerType& type, const State& state,
                          double dash_accel, double dash_dir_deg, int turns, double facing_rad,
                          int cycle) {
  Eigen::Vector2d position = state.self().position;
  Eigen::Vector2d velocity = state.self_velocity;
  double body = geo::deg_to_rad(state.self_body_deg);
  const int turned = std::min(turns, cycle);
  for (int n = 0; n < turned; ++n) {
    const double max_turn =
        geo::deg_to_rad(server.maxmoment) / (1.0 + type.inertia_moment * velocity.norm());
    body = geo::normalize_rad(body + std::clamp(geo::normalize_rad(facing_rad - body), -max_turn,
                                                max_turn));
    position += velocity;
    velocity *= type.player_decay;
  }
  const Eigen::Vector2d accel = geo::polar(dash_accel, body + geo::deg_to_rad(dash_dir_deg));
  for (int n = turned; n < cycle; ++n) {
    velocity += accel;
    if (const double speed = velocity.norm(); speed > type.player_speed_max) {
      velocity *= type.player_speed_max / speed;
    }
    position += velocity;
    velocity *= type.player_decay;
  }
  return position;
}

// Turns (at most `limit`) that face `off_rad` away at `speed`, each as far as
// maxmoment allows at that cycle's speed.
int turns_to_face(const rcss::params::ServerParams& server, const rcss::params::PlayerType& type,
                  double off_rad, double speed, int limit) {
  int turns = 0;
  double remaining = std::fabs(off_rad);
  while (remaining > 1e-9 && turns < limit) {
    remaining -= geo::deg_to_rad(server.maxmoment) / (1.0 + type.inertia_moment * speed);
    speed *= type.player_decay;
    ++turns;
  }
  return turns;
}

}  // namespace

std::optional<InterceptPlan> BodyModel::intercept(const State& state, int horizon) const {
  if (!state.ball.known()) {
    return std::nullopt;
  }
  const BallPath path(server_, state.ball.position, state.ball.velocity, horizon);
  const double control = control_radius();
  const double effort = state.self_effort > 0.0 ? state.self_effort : type_.effort_max;
  const GoalieReach dashes(*this);
  const auto accel_at = [&](double dir_deg) {
    return std::min(server_.max_dash_power * type_.dash_power_rate * effort * dashes.dash_rate(dir_deg),
                    server_.player_accel_max);
  };
  // Our dashes move us at most this far from our drift in k cycles: the
  // speed is capped, and the drift they may cancel decays.
  const auto dash_bound = [&](int k) {
    return k * type_.player_speed_max + state.self_velocity.norm() / (1.0 - type_.player_decay);
  };
  const double body = geo::deg_to_rad(state.self_body_deg);
  Eigen::Vector2d inertia = state.self().position;
  Eigen::Vector2d drift = state.self_velocity;
  for (int k = 0; k <= path.horizon(); ++k) {
    if (k > 0) {
      inertia += drift;
      drift *= type_.player_decay;
    }
    const Eigen::Vector2d& ball = path.at(k);
    const Eigen::Vector2d to_ball = ball - inertia;
    const double facing = geo::angle_of(to_ball);
    InterceptPlan plan;
    plan.cycles = k;
    plan.point = ball;
    if (to_ball.norm() <= control) {
      // The ball comes to us: face where it will be.
      plan.command = rcss::commands::Turn{
          turn_moment(state, geo::rad_to_deg(geo::normalize_rad(facing - body)))};
      return plan;
    }
    if (k == 0 || to_ball.norm() - control > dash_bound(k)) {
      continue;
    }
    // Forward along the body as it is, an omni-dash straight at the point,
    // then turns first: the first of these that reaches the ball by k.
    struct Way {
      int turns = 0;
      double dash_dir_deg = 0.0;
    };
    std::array<Way, kMaxChaseTurns + 2> ways{};
    std::size_t count = 1;
    const double omni = dashes.dash_direction(geo::rad_to_deg(geo::normalize_rad(facing - body)));
    if (std::fabs(omni) > kForwardDashDeg) {
      ways[count++] = {0, omni};
    }
    const int facing_turns = turns_to_face(server_, type_, geo::normalize_rad(facing - body),
                                           state.self_velocity.norm(), kMaxChaseTurns);
    for (int turns = 1; turns <= facing_turns && turns < k; ++turns) {
      ways[count++] = {turns, 0.0};
    }
    for (std::size_t i = 0; i < count; ++i) {
      const Way& way = ways[i];
      const double accel = accel_at(way.dash_dir_deg);
      const Eigen::Vector2d end =
          run_chase(server_, type_, state, accel, way.dash_dir_deg, way.turns, facing, k);
      const auto [gap, along] = segment_distance(ball, inertia, end);
      if (gap > control) {
        continue;
      }
      plan.turns = way.turns;
      plan.dash_direction = way.dash_dir_deg;
      if (way.turns > 0) {
        plan.command = rcss::commands::Turn{
            turn_moment(state, geo::rad_to_deg(geo::normalize_rad(facing - body)))};
        return plan;
      }
      // Full power, unless the first dash alone (it keeps carrying us,
      // decaying, until k) would take us past the point: then the power
      // whose dash carries us just there by k.
      const double carry = (1.0 - std::pow(type_.player_decay, k)) / (1.0 - type_.player_decay);
      const double power =
          accel * carry > along
              ? along / carry /
                    (type_.dash_power_rate * effort * dashes.dash_rate(way.dash_dir_deg))
              : server_.max_dash_power;
      rcss::commands::Dash dash{std::clamp(power, server_.min_dash_power, server_.max_dash_power),
                                std::nullopt};
      if (way.dash_dir_deg != 0.0) {
        dash.direction = way.dash_dir_deg;
      }
      plan.command = dash;
      return plan;
    }
  }
  return std::nullopt;
}

int BodyModel::opponent_cycles_to_ball(const State& state, const Eigen::Vector2d& from,
                                       int horizon) const {
  if (!state.ball.known()) {
    return horizon + 1;
  }
  const BallPath path(server_, state.ball.position, state.ball.velocity, horizon);
  Chaser opponent;
  opponent.position = from;
  opponent.type = rcss::params::PlayerType::from_defaults(server_);
  opponent.reach = opponent.type.kickable_area(server_);
  return first_reach_cycle(server_, opponent, path).value_or(horizon + 1);
}

std::optional<BodyCommand> BodyModel::go_to(const State& state, const Eigen::Vector2d& target,
                                            double tolerance, double max_power) const {
  const double distance = (target - state.self().position).norm();
  if (distance <= tolerance) {
    return std::nullopt;
  }
  const double angle = relative_angle(state, target);
  const double slack = std::max(geo::rad_to_deg(std::atan2(tolerance, distance)), kMinTurnDeg);
  if (std::fabs(angle) > std::min(slack, kMaxDashOffDeg)) {
    return rcss::commands::Turn{turn_moment(state, angle)};
  }
  const double speed = std::min(distance, type_.player_speed_max);
  const double power = std::min(dash_power_for_speed(state, speed), max_power);
  return rcss::commands::Dash{power, std::nullopt};
}

}  // namespace hamr::agent::controller::behaviors
