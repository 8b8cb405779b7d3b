#include "agent/controller/behaviors/pass.hpp"

#include "agent/controller/behaviors/interception.hpp"
#include "agent/controller/behaviors/kick_planner.hpp"
#include "agent/controller/behaviors/kick_to.hpp"
#include "agent/controller/behaviors/situation.hpp"
#include "rcss/geometry/field.hpp"

#include <array>
#include <cmath>
#include <utility>

namespace hamr::agent::controller::behaviors {

namespace {

constexpr double kMaxPass = 35.0;
constexpr double kMinPass = 3.0;
constexpr int kPassHorizon = 40;
// Our receiver is credited with a slightly smaller reach than the server's
// (its estimate and the kick carry noise).
constexpr double kOwnReachMargin = -0.2;
// Cycles the receiver should be ahead of every opponent for a pass to be
// fully safe.
constexpr int kSafeCycles = 4;
// A pass an opponent gets to first, with the receiver or a single cycle
// after him keeps this share of its rating: a cycle on our estimates is
// lost to a real opponent as often as not.
constexpr double kContested = 0.3;
constexpr int kContestedMargin = 1;
// A pass may arrive this much faster than the behavior's end speed (HELIOS
// base plays its passes about this fast: a slow ball is intercepted).
constexpr std::array<double, 3> kFasterBy = {0.0, 0.6, 1.2};
// The receiver cannot control a ball faster than this when he reaches it
// (3.0 after three cycles' decay, as HELIOS base's direct passes).
constexpr double kMaxReceiveSpeed = 2.5;

}  // namespace

Pass::Pass(std::string name, const BodyModel& model, double base_utility, double end_speed)
    : SoccerBehavior(std::move(name), model), base_utility_(base_utility), end_speed_(end_speed) {}

std::optional<PassChoice> Pass::choose(const State& state) const {
  if (!state.ball.known()) {
    return std::nullopt;
  }
  const auto& server = model().server();
  const auto mate_type = rcss::params::PlayerType::from_defaults(server);
  const KickPlanner planner(model(), state);
  const Eigen::Vector2d from = state.ball.position;
  const double offside = offside_line(state);
  std::optional<PassChoice> best;
  for (int unum = 1; unum <= State::kTeamSize; ++unum) {
    const auto& mate = state.teammates[static_cast<std::size_t>(unum - 1)];
    if (unum == state.self_unum || !mate.known() || mate.position.x() > offside) {
      continue;
    }
    for (const Eigen::Vector2d& point : receive_points(state, mate.position)) {
      if (!rcss::geometry::in_pitch(point, -1.0)) {
        continue;
      }
      const double length = (point - from).norm();
      if (length > kMaxPass || length < kMinPass) {
        continue;
      }
      // Of this point's speeds, the slowest at which the receiver is safely
      // first (kSafeCycles ahead: a faster try costs decision time), else
      // the slowest with the best margin: a pass won by a cycle on our
      // estimates is lost to a real opponent as often as not.
      std::optional<Race> point_race;
      double point_end_speed = end_speed_;
      for (const double extra : kFasterBy) {
        const double end_speed = end_speed_ + extra;
        const double first_speed = model().first_speed(length, end_speed);
        if (extra > 0.0 && first_speed >= server.ball_speed_max) {
          break;
        }
        const auto raced = race(state, planner, mate, mate_type, from,
                                (point - from) / length * first_speed);
        if (raced && (!point_race || raced->margin > point_race->margin)) {
          point_race = raced;
          point_end_speed = end_speed;
        }
        // The receiver is safely first already, or the kick cannot go faster.
        if ((point_race && point_race->margin >= kSafeCycles) || (raced && !raced->full_speed)) {
          break;
        }
      }
      if (!point_race) {
        continue;
      }
      double utility = base_utility_ + 0.25 * ramp(point_race->margin, 0.0, kSafeCycles) +
                       0.25 * ramp(point.x() - from.x(), -10.0, 20.0);
      if (point_race->margin <= kContestedMargin) {
        utility *= kContested;
      }
      if (unum == preferred_) {
        utility += 0.1;
      }
      if (!best || utility > best->utility) {
        best = PassChoice{unum, point, point_end_speed, point_race->received, utility};
      }
    }
  }
  return best;
}

std::optional<Pass::Race> Pass::race(const State& state, const KickPlanner& planner,
                                     const world::PlayerEstimate& mate,
                                     const rcss::params::PlayerType& mate_type,
                                     const Eigen::Vector2d& from,
                                     const Eigen::Vector2d& velocity) const {
  const auto& server = model().server();
  const auto sequence = planner.plan(velocity);
  if (!sequence) {
    return std::nullopt;
  }
  const int delay = sequence->steps - 1;
  const BallPath path(server, from, sequence->final_velocity, kPassHorizon);
  if (rolls_into_our_goal_area(path)) {
    return std::nullopt;
  }
  Chaser receiver = chaser_for(server, mate, state.cycle, mate_type, kOwnReachMargin, 0);
  receiver.head_start = delay;
  const auto received = first_reach_cycle(server, receiver, path);
  if (!received) {
    return std::nullopt;
  }
  const double arrival_speed =
      sequence->final_velocity.norm() * std::pow(server.ball_decay, *received);
  if (arrival_speed > kMaxReceiveSpeed) {
    return std::nullopt;
  }
  const auto taken =
      first_opponent_cycle(server, state, path, *received + kSafeCycles, false, delay);
  // Capped one past "safe", so margins beyond it compare equal.
  return Race{taken ? *taken - *received : kSafeCycles + 1, *received + delay,
              sequence->reaches};
}

Vote Pass::do_gen_action(const State& state) {
  if (!model().kickable(state)) {
    return {};
  }
  const auto choice = choose(state);
  if (!choice) {
    return {};
  }
  return kick_vote(model(), state, choice->point, choice->end_speed, choice->utility);
}

}  // namespace hamr::agent::controller::behaviors
