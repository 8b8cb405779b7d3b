#pragma once

#include <Eigen/Core>

#include <array>
#include <optional>
#include <string_view>

namespace hamr::agent::sequencer {

// The thesis' formations (§4.2.2), named defenders-midfielders-forwards.
enum class FormationKind { F424, F442, F433, F334, F244, Kickoff };

// "4-2-4", "4-4-2", "4-3-3", "3-3-4", "2-4-4", "kickoff".
std::string_view to_string(FormationKind kind);
std::optional<FormationKind> formation_from_string(std::string_view text);

// A formation: a table of home positions per uniform number (1 = goalie,
// then defenders, midfielders, forwards) for the ball on the centre spot,
// in the team frame (we attack +x), and the ball-dependent shift that moves
// the block with the ball: x += 0.5·ball.x, y += 0.25·ball.y (0.5·ball.y
// with the ball in our half: the block closes up on the ball's side), then
// x is kept within [−48, offside_line − 1] and y within ±32; with the ball
// at x < −20 the back line (base x ≤ −30) stays no more than 6 m behind
// the ball, between it and the goal. The goalie stays
// 2.5 m off the goal line, y = ball.y/10. The kickoff formation does not
// shift and keeps everyone in our half outside the centre circle. A plain
// value.
class Formation {
 public:
  static constexpr int kPlayers = 11;

  // The table for `kind`.
  [[nodiscard]] static const Formation& of(FormationKind kind);

  [[nodiscard]] FormationKind kind() const { return kind_; }
  // The unshifted home of `unum` (1..11; others give the goalie's).
  [[nodiscard]] Eigen::Vector2d base(int unum) const;
  // Home of `unum` for the ball at `ball` and our attackers' `offside_line`.
  [[nodiscard]] Eigen::Vector2d home(int unum, const Eigen::Vector2d& ball,
                                     double offside_line) const;

 private:
  Formation(FormationKind kind, std::array<Eigen::Vector2d, kPlayers> table)
      : kind_(kind), table_(table) {}

  FormationKind kind_;
  std::array<Eigen::Vector2d, kPlayers> table_;
};

}  // namespace hamr::agent::sequencer
