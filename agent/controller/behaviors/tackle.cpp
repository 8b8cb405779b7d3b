#include "agent/controller/behaviors/tackle.hpp"

#include "agent/controller/behaviors/interception.hpp"
#include "agent/controller/behaviors/situation.hpp"
#include "rcss/geometry/angles.hpp"
#include "rcss/geometry/field.hpp"

#include <cmath>

namespace hamr::agent::controller::behaviors {

namespace geo = rcss::geometry;

namespace {

constexpr int kTackleDirections = 36;
constexpr int kTackleHorizon = 30;
// A tackle this sure is worth its freeze; nearer our goal, a less sure one.
constexpr double kSure = 0.8;
constexpr double kSureNearGoal = 0.6;
constexpr double kNearGoal = 20.0;
constexpr double kLeast = 0.5;
constexpr double kDecisive = 0.97;
constexpr double kFallback = 0.6;
constexpr double kGoalAngleSigma = 40.0;
constexpr double kOpponentCyclesSigma = 10.0;

// Whether the rolling ball crosses our goal line inside the mouth (1 m of
// margin beyond each post).
bool rolls_into_our_goal(const BallPath& path, double goal_width) {
  for (int k = 1; k <= path.horizon(); ++k) {
    const Eigen::Vector2d& a = path.at(k - 1);
    const Eigen::Vector2d& b = path.at(k);
    if (b.x() <= -geo::kPitchHalfLength && a.x() > -geo::kPitchHalfLength) {
      const double t = (a.x() + geo::kPitchHalfLength) / (a.x() - b.x());
      const double y = a.y() + t * (b.y() - a.y());
      return std::fabs(y) <= goal_width / 2.0 + 1.0;
    }
  }
  return false;
}

// 0 for a ball moving straight at our goal, towards 1 the further its
// course turns away (Gaussian, 40°); 0.5 for a ball left at rest.
double away_from_our_goal(const Eigen::Vector2d& ball, const Eigen::Vector2d& velocity) {
  if (velocity.norm() < 0.01) {
    return 0.5;
  }
  const Eigen::Vector2d to_goal = our_goal() - ball;
  const double diff = std::fabs(geo::normalize_deg(
      geo::rad_to_deg(std::atan2(velocity.y(), velocity.x()) - std::atan2(to_goal.y(), to_goal.x()))));
  return 1.0 - std::exp(-diff * diff / (2.0 * kGoalAngleSigma * kGoalAngleSigma));
}

// Towards 1 the longer the opponents need to get the ball (Gaussian, 10
// cycles).
double time_rate(int cycles) {
  const double k = static_cast<double>(cycles);
  return 1.0 - std::exp(-k * k / (2.0 * kOpponentCyclesSigma * kOpponentCyclesSigma));
}

}  // namespace

double Tackle::success_probability(const State& state) const {
  if (!state.ball.known()) {
    return 0.0;
  }
  const auto& server = model().server();
  const Eigen::Vector2d rel = state.ball.position - state.self().position;
  const double body = geo::deg_to_rad(state.self_body_deg);
  const double x = rel.x() * std::cos(-body) - rel.y() * std::sin(-body);
  const double y = rel.x() * std::sin(-body) + rel.y() * std::cos(-body);
  const double reach = x > 0.0 ? server.tackle_dist : server.tackle_back_dist;
  if (std::fabs(reach) <= 1.0e-5) {
    return 0.0;
  }
  const double fail = std::pow(std::fabs(x) / reach, server.tackle_exponent) +
                      std::pow(std::fabs(y) / server.tackle_width, server.tackle_exponent);
  return fail < 1.0 ? 1.0 - fail : 0.0;
}

Eigen::Vector2d Tackle::ball_velocity_after(const State& state, double direction) const {
  const auto& server = model().server();
  const double dir = std::clamp(direction, -180.0, 180.0);
  const Eigen::Vector2d rel = state.ball.position - state.self().position;
  const double ball_angle =
      std::fabs(geo::normalize_deg(geo::rad_to_deg(std::atan2(rel.y(), rel.x())) -
                                   state.self_body_deg));
  const double power =
      (server.max_back_tackle_power +
       (server.max_tackle_power - server.max_back_tackle_power) * (1.0 - std::fabs(dir) / 180.0)) *
      server.tackle_power_rate * (1.0 - 0.5 * ball_angle / 180.0);
  const double angle = geo::deg_to_rad(state.self_body_deg + dir);
  Eigen::Vector2d velocity =
      state.ball.velocity + power * Eigen::Vector2d(std::cos(angle), std::sin(angle));
  if (velocity.norm() > server.ball_speed_max) {
    velocity *= server.ball_speed_max / velocity.norm();
  }
  return velocity;
}

std::optional<double> Tackle::rating(const State& state, double direction) const {
  const auto& server = model().server();
  const Eigen::Vector2d velocity = ball_velocity_after(state, direction);
  const BallPath path(server, state.ball.position, velocity, kTackleHorizon);
  if (rolls_into_our_goal(path, server.goal_width)) {
    return std::nullopt;
  }
  // The race starts once the tackled ball has moved: from its next
  // position, every opponent with the cycle it runs meanwhile.
  const BallPath moved(server, path.at(1), velocity * server.ball_decay, kTackleHorizon - 1);
  const int reached =
      first_opponent_cycle(server, state, moved, moved.horizon(), false, 1).value_or(kTackleHorizon);
  return away_from_our_goal(state.ball.position, velocity) * time_rate(reached);
}

std::optional<Tackle::Choice> Tackle::best_direction(const State& state) const {
  std::optional<Choice> best;
  double best_score = -1.0;
  for (int i = 0; i < kTackleDirections; ++i) {
    const double direction = -180.0 + 360.0 * i / kTackleDirections;
    const auto score = rating(state, direction);
    if (score && *score > best_score) {
      best_score = *score;
      best = Choice{direction, ball_velocity_after(state, direction)};
    }
  }
  return best;
}

bool Tackle::charges(const State& state) const {
  const auto& server = model().server();
  const auto type = rcss::params::PlayerType::from_defaults(server);
  const Eigen::Vector2d self = state.self().position;
  const Eigen::Vector2d to_ball = state.ball.position - self;
  const double distance = to_ball.norm();
  if (distance < 1e-9) {
    return false;
  }
  const Eigen::Vector2d along = to_ball / distance;
  for (const auto& opponent : state.opponents) {
    if (!opponent.known() ||
        (state.ball.position - opponent.position).norm() > type.kickable_area(server)) {
      continue;
    }
    // The server's charge: the holder between us and the ball (nearer than
    // it, within both bodies of our line to it), his back to us.
    const Eigen::Vector2d rel = opponent.position - self;
    const double ahead = rel.dot(along);
    const double aside = std::fabs(rel.x() * along.y() - rel.y() * along.x());
    if (rel.norm() > distance || ahead < 0.0 ||
        aside > type.player_size + model().type().player_size) {
      continue;
    }
    if (opponent.body_deg) {
      const double facing = geo::rad_to_deg(geo::angle_of(along));
      if (std::fabs(geo::normalize_deg(*opponent.body_deg - facing)) > 90.0) {
        continue;
      }
    }
    return true;
  }
  return false;
}

Vote Tackle::do_gen_action(const State& state) {
  if (!state.ball.known() || model().kickable(state)) {
    return {};
  }
  const double opponent_kickable =
      rcss::params::PlayerType::from_defaults(model().server()).kickable_area(model().server());
  if (nearest_opponent(state, state.ball.position) > opponent_kickable) {
    return {};
  }
  const double p = success_probability(state);
  if (p < kLeast || charges(state)) {
    return {};
  }
  const auto choice = best_direction(state);
  if (!choice) {
    return {};
  }
  const bool near_goal = (state.ball.position - our_goal()).norm() <= kNearGoal;
  const bool decisive = p >= kSure || (near_goal && p >= kSureNearGoal);
  return body_vote(rcss::commands::Tackle{choice->direction, std::nullopt},
                   decisive ? kDecisive : kFallback * p);
}

}  // namespace hamr::agent::controller::behaviors
