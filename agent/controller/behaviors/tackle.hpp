#pragma once

#include "agent/controller/behaviors/soccer_behavior.hpp"

#include <Eigen/Core>

#include <optional>

namespace hamr::agent::controller::behaviors {

// Tackle: takes the ball off an opponent who has it under control (within
// his kickable area) when we cannot kick it ourselves. Success probability
// as rcssserver's Player::tackle: 1 − ((|x|/d)^e + (|y|/tackle_width)^e)
// for the ball at (x, y) in body coordinates, d = tackle_dist ahead or
// tackle_back_dist behind, e = tackle_exponent.
//
// Direction: the server's v12+ tackle pushes the ball by
// (max_back_tackle_power + (max_tackle_power − max_back_tackle_power)·
// (1 − |dir|/180°))·tackle_power_rate·(1 − 0.5·|ball angle|/180°) along
// body + dir, added to the ball's velocity. Of 36 directions the tackle
// takes the best by (1 − e^(−a²/2·40²))·(1 − e^(−k²/2·10²)): a, how far
// (degrees) the ball's course turns from the direction of our goal; k, the
// cycles until the first opponent reaches it after it has moved (30 when
// none does); never one rolling into our goal mouth. A tackle "towards
// their goal" from a body facing our goal pushes with power 0 and leaves
// the ball to the dribbler.
//
// Utility: a failed tackle freezes us tackle_cycles, so it is decisive
// (0.97, above every interception: a ball the opponent controls is his to
// kick first) only when p ≥ 0.8, or p ≥ 0.6 with the ball within 20 m of
// our goal; else 0.6·p when p ≥ 0.5; declines below, and when the tackle
// would be a charge (`charges`).
class Tackle : public SoccerBehavior {
 public:
  using SoccerBehavior::SoccerBehavior;

  struct Choice {
    double direction = 0.0;  // relative to the body, degrees
    Eigen::Vector2d ball_velocity{0.0, 0.0};  // the ball's velocity after the tackle
  };

  // The tackle success probability for the ball where it is now.
  [[nodiscard]] double success_probability(const State& state) const;

  // The ball's velocity right after a successful tackle in `direction`
  // (degrees relative to the body), by the server's model.
  [[nodiscard]] Eigen::Vector2d ball_velocity_after(const State& state, double direction) const;

  // The rating of a tackle in `direction` (see above); nothing for one
  // whose ball rolls into our goal.
  [[nodiscard]] std::optional<double> rating(const State& state, double direction) const;

  // The best of 36 directions (every 10° from −180°) by rating; nothing
  // when every one sends the ball into our goal.
  [[nodiscard]] std::optional<Choice> best_direction(const State& state) const;

  // True when a tackle now would be the server's charge (foul_charge, a
  // free kick to them at foul_detect_probability; HELIOS base scored from
  // most of the ones our tackles gave it in our half): an opponent who has
  // the ball in his kickable area stands between us and the ball — nearer
  // than it, within both players' radii of our line to it — with his back
  // to us (body within 90° of that line; assumed when his body is unknown).
  // The server also asks that he dashed this or last cycle, which we
  // cannot see: a holder is taken to be dribbling.
  [[nodiscard]] bool charges(const State& state) const;

 protected:
  Vote do_gen_action(const State& state) override;
};

}  // namespace hamr::agent::controller::behaviors
