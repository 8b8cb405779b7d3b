#include "agent/controller/behaviors/clear_ball.hpp"

#include "agent/controller/behaviors/interception.hpp"
#include "agent/controller/behaviors/situation.hpp"
#include "rcss/geometry/angles.hpp"
#include "rcss/geometry/field.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace hamr::agent::controller::behaviors {

namespace geo = rcss::geometry;

namespace {

constexpr double kOurThird = -geo::kPitchLength / 6.0;
constexpr double kPressure = 4.0;
// The aim is turned by up to this much, in these steps, degrees.
constexpr int kMaxTurnDeg = 60;
constexpr int kTurnStepDeg = 10;
// A clearance never goes further than this off straight upfield, degrees.
constexpr double kMaxOffUpfieldDeg = 85.0;
// Cycles of the ball's path raced; an opponent who needs more than
// kSafeCycles is as good as none.
constexpr int kHorizon = 30;
constexpr int kSafeCycles = 12;
// A clearance is ours when a team-mate has it this many cycles before every
// opponent; margins beyond kOursCycles compare equal.
constexpr int kClaimCycles = 2;
constexpr int kOursCycles = 6;
// Team-mates are credited with a slightly smaller reach than the server's
// (their estimates and the kick carry noise), and seen this recently.
constexpr double kMateReachMargin = -0.2;
constexpr int kMateMaxAge = 20;

// The first cycle, by `last_cycle`, a team-mate of ours (not the kicker) can
// have the ball of `path`, running from where we last saw him once the ball
// leaves after `delay` positioning kicks.
std::optional<int> first_teammate_cycle(const rcss::params::ServerParams& server,
                                        const State& state, const BallPath& path, int delay,
                                        int last_cycle) {
  if (last_cycle < 0) {
    return std::nullopt;
  }
  const auto type = rcss::params::PlayerType::from_defaults(server);
  std::optional<int> first;
  for (int unum = 1; unum <= State::kTeamSize; ++unum) {
    const auto& mate = state.teammates[static_cast<std::size_t>(unum - 1)];
    if (unum == state.self_unum || !mate.known() || state.cycle - mate.seen_cycle > kMateMaxAge) {
      continue;
    }
    Chaser chaser = chaser_for(server, mate, state.cycle, type, kMateReachMargin, 0);
    chaser.head_start = delay;
    const int limit = first ? *first - 1 : last_cycle;
    if (const auto cycle = first_reach_cycle(server, chaser, path, limit)) {
      first = cycle;
    }
  }
  return first;
}

}  // namespace

Eigen::Vector2d ClearBall::target(const Eigen::Vector2d& from) {
  const double x = std::min(from.x() + 30.0, geo::kPitchHalfLength - 5.0);
  const double y = (from.y() < 0.0 ? -1.0 : 1.0) * (geo::kPitchHalfWidth - 8.0);
  return {x, y};
}

std::optional<ClearBall::Choice> ClearBall::choose(const State& state) const {
  if (!model().kickable(state)) {
    return std::nullopt;
  }
  const auto& server = model().server();
  const KickPlanner planner(model(), state);
  const Eigen::Vector2d from = state.ball.position;
  const double aim = geo::angle_of(target(from) - from);
  std::optional<Choice> best;
  std::pair<int, int> best_score{-1, -1};
  // From the aim outwards (0, −10, +10, −20, …): equal races keep the
  // direction nearest it.
  for (int step = 0; step <= 2 * (kMaxTurnDeg / kTurnStepDeg); ++step) {
    const int turn = (step % 2 == 1 ? -1 : 1) * ((step + 1) / 2) * kTurnStepDeg;
    const double direction = geo::normalize_rad(aim + geo::deg_to_rad(turn));
    if (std::fabs(geo::rad_to_deg(direction)) > kMaxOffUpfieldDeg) {
      continue;
    }
    const auto sequence = planner.plan(geo::polar(server.ball_speed_max, direction));
    if (!sequence) {
      continue;
    }
    const BallPath path(server, from, sequence->final_velocity, kHorizon);
    if (rolls_into_our_goal_area(path)) {
      continue;
    }
    const int delay = sequence->steps - 1;
    const auto opponent = first_opponent_cycle(server, state, path, kHorizon, false, delay);
    // A team-mate later than this does not make the clearance ours.
    const auto mate = first_teammate_cycle(
        server, state, path, delay,
        opponent ? *opponent - kClaimCycles : path.horizon());
    const int margin = mate ? opponent.value_or(kHorizon + 1) - *mate : 0;
    // Ours first (the wider the margin the better), else the latest
    // opponent.
    const std::pair<int, int> score =
        mate && margin >= kClaimCycles
            ? std::pair{1, std::min(margin, kOursCycles)}
            : std::pair{0, std::min(opponent.value_or(kSafeCycles), kSafeCycles)};
    if (score > best_score) {
      best_score = score;
      best = Choice{*sequence, opponent, score.first == 1 ? mate : std::nullopt};
    }
  }
  return best;
}

Vote ClearBall::do_gen_action(const State& state) {
  const auto choice = choose(state);
  if (!choice) {
    return {};
  }
  const Eigen::Vector2d from = state.ball.position;
  const double pressure = nearest_opponent(state, from);
  double utility = 0.1;
  if (from.x() < kOurThird) {
    utility = pressure < kPressure ? 0.8 : 0.6;
  } else if (from.x() < 0.0) {
    utility = 0.15 + 0.4 * ramp(kPressure - pressure, 0.0, 3.0);
  }
  return body_vote(choice->sequence.kick, utility);
}

}  // namespace hamr::agent::controller::behaviors
