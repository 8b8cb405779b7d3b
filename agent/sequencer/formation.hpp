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
// x is kept within [−48, offside_line − 1] and y within ±32. With the ball
// in our half (x < 0) the back line (base x ≤ −30) stands as one flat line
// instead (back_line_spot). The goalie stays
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
  // The back line with the ball in our half: its players (base x ≤ −30,
  // ordered by base y) in one flat line between 6 m (ball at x ≤ −36) and
  // 30 m (ball on the halfway line) behind the ball, never deeper than
  // x = −47 nor beyond offside_line − 1; spaced 8 m (deep) to 12 m apart,
  // centred on 0.5·ball.y as far as keeps the line's far end within 3 m of
  // the goal's far post. Against HELIOS base the back four, each on its own
  // 0.5·ball.x shift and the cover point 6.5 m from goal, met in one spot
  // and left the 8–16 m in front of goal to the shooters (issue 15).
  [[nodiscard]] Eigen::Vector2d back_line_spot(int unum, const Eigen::Vector2d& ball,
                                               double offside_line) const;

  Formation(FormationKind kind, std::array<Eigen::Vector2d, kPlayers> table)
      : kind_(kind), table_(table) {}

  FormationKind kind_;
  std::array<Eigen::Vector2d, kPlayers> table_;
};

}  // namespace hamr::agent::sequencer
