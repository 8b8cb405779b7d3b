#include "agent/sequencer/formation.hpp"

#include "rcss/geometry/field.hpp"

#include <algorithm>
#include <utility>

namespace hamr::agent::sequencer {

namespace {

using V = Eigen::Vector2d;

constexpr double kShiftX = 0.5;
constexpr double kShiftY = 0.25;
// With the ball in our half the block closes up on the ball's side, and
// its width narrows to this share.
constexpr double kDefendShiftY = 0.5;
constexpr double kDefendWidth = 0.75;
// With the ball in our half the forwards (base x > 0) drop back with this
// share of the ball's x, the others with kShiftX: they stand just upfield
// of the block, where our clearances and their passes out of it land,
// instead of waiting near the halfway line (issue 15).
constexpr double kDefendShiftXForwards = 0.8;
// The back line: the players whose base x is at most this.
constexpr double kBackLineX = -30.0;
constexpr double kMinX = -48.0;
// The back line with the ball in our half (back_line_spot): one flat line this far
// behind the ball, from kLineBehindDeep with the ball at kLineDeepBall or
// deeper to kLineBehindHalfway with it on the halfway line, never behind
// kLineLowest (the goal area's edge); the line's players spaced from
// kLineSpacingDeep to kLineSpacingWide apart, centred on kDefendShiftY·ball.y
// but never so far aside that the line's far end is more than kLineGoalCover
// inside the goal's far post.
constexpr double kLineDeepBall = -36.0;
constexpr double kLineBehindDeep = 6.0;
constexpr double kLineBehindHalfway = 30.0;
constexpr double kLineLowest = -47.0;
constexpr double kLineSpacingDeep = 8.0;
constexpr double kLineSpacingWide = 12.0;
constexpr double kLineGoalCover = 3.0;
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
  const bool defending = ball.x() < 0.0;
  if (defending && at.x() <= kBackLineX) {
    return back_line_spot(unum, ball, offside_line);
  }
  const double shift_x = defending && at.x() > 0.0 ? kDefendShiftXForwards : kShiftX;
  const double x =
      std::clamp(at.x() + shift_x * ball.x(), kMinX, std::max(kMinX, offside_line - 1.0));
  const double y = std::clamp((defending ? kDefendWidth : 1.0) * at.y() +
                                  (defending ? kDefendShiftY : kShiftY) * ball.y(),
                              -kMaxY, kMaxY);
  return {x, y};
}

Eigen::Vector2d Formation::back_line_spot(int unum, const Eigen::Vector2d& ball,
                                          double offside_line) const {
  int members = 0;
  int index = 0;
  const Eigen::Vector2d own = base(unum);
  for (int other = 2; other <= kPlayers; ++other) {
    const Eigen::Vector2d at = base(other);
    if (at.x() <= kBackLineX) {
      ++members;
      if (at.y() < own.y() || (at.y() == own.y() && other < unum)) {
        ++index;
      }
    }
  }
  // 0 with the ball at kLineDeepBall or deeper, 1 on the halfway line.
  const double depth = std::clamp((ball.x() - kLineDeepBall) / -kLineDeepBall, 0.0, 1.0);
  const double behind = kLineBehindDeep + depth * (kLineBehindHalfway - kLineBehindDeep);
  const double x =
      std::clamp(ball.x() - behind, kLineLowest, std::max(kLineLowest, offside_line - 1.0));
  const double spacing = kLineSpacingDeep + depth * (kLineSpacingWide - kLineSpacingDeep);
  const double half_width = 0.5 * spacing * (members - 1);
  const double most_aside =
      std::max(0.0, half_width - rcss::geometry::kGoalWidth / 2.0 + kLineGoalCover);
  const double centre = std::clamp(kDefendShiftY * ball.y(), -most_aside, most_aside);
  const double y = std::clamp(centre - half_width + spacing * index, -kMaxY, kMaxY);
  return {x, y};
}

}  // namespace hamr::agent::sequencer
