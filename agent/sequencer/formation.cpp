#include "agent/sequencer/formation.hpp"

#include <algorithm>
#include <utility>

namespace hamr::agent::sequencer {

namespace {

using V = Eigen::Vector2d;

constexpr double kShiftX = 0.5;
constexpr double kShiftY = 0.25;
// With the ball in our half the block closes up on the ball's side.
constexpr double kDefendShiftY = 0.5;
// With the ball within this x of our goal line's side (x < −20) the back
// line (home x ≤ −30) stays at most this far behind the ball, so it stands
// between the ball and the goal instead of on the goal area's edge.
constexpr double kDeepBall = -20.0;
constexpr double kBackLineX = -30.0;
constexpr double kBehindBall = 6.0;
constexpr double kMinX = -48.0;
constexpr double kMaxY = 32.0;
constexpr double kGoalieX = -50.0;

constexpr std::array<std::pair<FormationKind, std::string_view>, 6> kFormationNames = {{
    {FormationKind::F424, "4-2-4"},
    {FormationKind::F442, "4-4-2"},
    {FormationKind::F433, "4-3-3"},
    {FormationKind::F334, "3-3-4"},
    {FormationKind::F244, "2-4-4"},
    {FormationKind::Kickoff, "kickoff"},
}};

}  // namespace

std::string_view to_string(FormationKind kind) {
  for (const auto& [value, name] : kFormationNames) {
    if (value == kind) {
      return name;
    }
  }
  return "";
}

std::optional<FormationKind> formation_from_string(std::string_view text) {
  for (const auto& [value, name] : kFormationNames) {
    if (name == text) {
      return value;
    }
  }
  return std::nullopt;
}

const Formation& Formation::of(FormationKind kind) {
  static const Formation k424(FormationKind::F424,
                              {V(kGoalieX, 0), V(-36, -20), V(-38, -7), V(-38, 7), V(-36, 20),
                               V(-18, -8), V(-18, 8), V(3, -22), V(5, -7), V(5, 7), V(3, 22)});
  static const Formation k442(FormationKind::F442,
                              {V(kGoalieX, 0), V(-36, -20), V(-38, -7), V(-38, 7), V(-36, 20),
                               V(-15, -20), V(-17, -7), V(-17, 7), V(-15, 20), V(5, -8), V(5, 8)});
  static const Formation k433(FormationKind::F433,
                              {V(kGoalieX, 0), V(-36, -20), V(-38, -7), V(-38, 7), V(-36, 20),
                               V(-18, -12), V(-20, 0), V(-18, 12), V(5, -20), V(7, 0), V(5, 20)});
  static const Formation k334(FormationKind::F334,
                              {V(kGoalieX, 0), V(-36, -14), V(-38, 0), V(-36, 14), V(-16, -18),
                               V(-18, 0), V(-16, 18), V(5, -22), V(7, -7), V(7, 7), V(5, 22)});
  static const Formation k244(FormationKind::F244,
                              {V(kGoalieX, 0), V(-32, -9), V(-32, 9), V(-12, -24), V(-14, -8),
                               V(-14, 8), V(-12, 24), V(8, -22), V(10, -7), V(10, 7), V(8, 22)});
  static const Formation kKickoff(FormationKind::Kickoff,
                                  {V(kGoalieX, 0), V(-36, -20), V(-38, -7), V(-38, 7),
                                   V(-36, 20), V(-20, -8), V(-20, 8), V(-6, -22), V(-10, -2),
                                   V(-10, 2), V(-6, 22)});
  switch (kind) {
    case FormationKind::F424:
      return k424;
    case FormationKind::F442:
      return k442;
    case FormationKind::F433:
      return k433;
    case FormationKind::F334:
      return k334;
    case FormationKind::F244:
      return k244;
    case FormationKind::Kickoff:
      return kKickoff;
  }
  return kKickoff;
}

Eigen::Vector2d Formation::base(int unum) const {
  if (unum < 1 || unum > kPlayers) {
    return table_[0];
  }
  return table_[static_cast<std::size_t>(unum - 1)];
}

Eigen::Vector2d Formation::home(int unum, const Eigen::Vector2d& ball, double offside_line) const {
  const Eigen::Vector2d at = base(unum);
  if (kind_ == FormationKind::Kickoff) {
    return at;
  }
  if (unum == 1) {
    return {kGoalieX, ball.y() / 10.0};
  }
  double lowest = kMinX;
  if (ball.x() < kDeepBall && at.x() <= kBackLineX) {
    lowest = std::max(kMinX, ball.x() - kBehindBall);
  }
  const double x =
      std::clamp(at.x() + kShiftX * ball.x(), lowest, std::max(lowest, offside_line - 1.0));
  const double shift_y = ball.x() < 0.0 ? kDefendShiftY : kShiftY;
  const double y = std::clamp(at.y() + shift_y * ball.y(), -kMaxY, kMaxY);
  return {x, y};
}

}  // namespace hamr::agent::sequencer
