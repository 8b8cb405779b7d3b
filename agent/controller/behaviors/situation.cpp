#include "agent/controller/behaviors/situation.hpp"

#include "rcss/geometry/field.hpp"

#include <algorithm>
#include <optional>

namespace hamr::agent::controller::behaviors {

namespace {

using rcss::PlayMode;
using rcss::Side;

// The side named by the mode's suffix and whether that side is the taker
// (true) or the offender (false); nothing for modes without a side.
struct ModeSide {
  Side side = Side::Left;
  bool taker = true;
};

std::optional<ModeSide> mode_side(PlayMode mode) {
  switch (mode) {
    case PlayMode::KickOffL:
    case PlayMode::KickInL:
    case PlayMode::FreeKickL:
    case PlayMode::CornerKickL:
    case PlayMode::GoalKickL:
    case PlayMode::PenaltyKickL:
    case PlayMode::IndirectFreeKickL:
    case PlayMode::PenaltySetupL:
    case PlayMode::PenaltyReadyL:
    case PlayMode::PenaltyTakenL:
      return ModeSide{Side::Left, true};
    case PlayMode::KickOffR:
    case PlayMode::KickInR:
    case PlayMode::FreeKickR:
    case PlayMode::CornerKickR:
    case PlayMode::GoalKickR:
    case PlayMode::PenaltyKickR:
    case PlayMode::IndirectFreeKickR:
    case PlayMode::PenaltySetupR:
    case PlayMode::PenaltyReadyR:
    case PlayMode::PenaltyTakenR:
      return ModeSide{Side::Right, true};
    case PlayMode::GoalL:
    case PlayMode::OffsideL:
    case PlayMode::FoulChargeL:
    case PlayMode::FoulPushL:
    case PlayMode::FoulMultipleAttackL:
    case PlayMode::FoulBallOutL:
    case PlayMode::BackPassL:
    case PlayMode::FreeKickFaultL:
    case PlayMode::CatchFaultL:
    case PlayMode::IllegalDefenseL:
      return ModeSide{Side::Left, false};
    case PlayMode::GoalR:
    case PlayMode::OffsideR:
    case PlayMode::FoulChargeR:
    case PlayMode::FoulPushR:
    case PlayMode::FoulMultipleAttackR:
    case PlayMode::FoulBallOutR:
    case PlayMode::BackPassR:
    case PlayMode::FreeKickFaultR:
    case PlayMode::CatchFaultR:
    case PlayMode::IllegalDefenseR:
      return ModeSide{Side::Right, false};
    default:
      return std::nullopt;
  }
}

}  // namespace

ModeOwner mode_owner(const State& state) {
  const auto named = mode_side(state.play_mode);
  if (!named) {
    return ModeOwner::None;
  }
  const bool ours = (named->side == state.side) == named->taker;
  return ours ? ModeOwner::Us : ModeOwner::Them;
}

Eigen::Vector2d their_goal() { return {rcss::geometry::kPitchHalfLength, 0.0}; }

Eigen::Vector2d our_goal() { return {-rcss::geometry::kPitchHalfLength, 0.0}; }

double lane_clearance(const State& state, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                      double far) {
  const Eigen::Vector2d lane = to - from;
  const double length2 = lane.squaredNorm();
  double best = far;
  for (const auto& opponent : state.opponents) {
    if (!opponent.known()) {
      continue;
    }
    const double t =
        length2 > 0.0 ? std::clamp((opponent.position - from).dot(lane) / length2, 0.0, 1.0) : 0.0;
    best = std::min(best, (opponent.position - (from + t * lane)).norm());
  }
  return best;
}

double nearest_opponent(const State& state, const Eigen::Vector2d& point, int* unum, double far) {
  double best = far;
  int best_unum = 0;
  for (int i = 0; i < State::kTeamSize; ++i) {
    const auto& opponent = state.opponents[static_cast<std::size_t>(i)];
    if (opponent.known() && (opponent.position - point).norm() < best) {
      best = (opponent.position - point).norm();
      best_unum = i + 1;
    }
  }
  if (unum != nullptr) {
    *unum = best_unum;
  }
  return best;
}

double offside_line(const State& state) {
  double deepest = 0.0;
  double second = 0.0;
  for (const auto& opponent : state.opponents) {
    if (!opponent.known()) {
      continue;
    }
    const double x = opponent.position.x();
    if (x > deepest) {
      second = deepest;
      deepest = x;
    } else if (x > second) {
      second = x;
    }
  }
  const double ball = state.ball.known() ? state.ball.position.x() : 0.0;
  return std::max({second, ball, 0.0});
}

double ramp(double value, double lo, double hi) {
  if (hi <= lo) {
    return value >= hi ? 1.0 : 0.0;
  }
  return std::clamp((value - lo) / (hi - lo), 0.0, 1.0);
}

}  // namespace hamr::agent::controller::behaviors
