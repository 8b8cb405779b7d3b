#pragma once

#include "agent/controller/behaviors/body_model.hpp"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace hamr::agent::controller::behaviors {

// A kick sequence the planner chose: the kick to send now, how many kicks
// the whole sequence takes and the ball velocity after its last kick.
struct KickSequence {
  rcss::commands::Kick kick;
  int steps = 1;
  Eigen::Vector2d final_velocity{0.0, 0.0};
  // True when the final velocity is the one asked for (within 0.01 m/cycle).
  bool reaches = false;
};

// Multi-step kicks (Controller skill): one kick gets only as much speed as
// the ball's place allows (kick_rate falls with the ball's distance and
// angle from the body) and ball_accel_max permits, so a ball behind or
// beside the robot leaves slowly. The planner can first kick the ball to a
// spot in the kickable area of the robot's next position — rings at 30%,
// 55% and 80% of the kickable margin beyond the player and ball radii, 24
// directions around the body — from where the second kick reaches the
// wanted velocity, the first kick's velocity already pointing the ball's way.
// Both kicks follow the server's model: the ball moves by its velocity after
// the kick, which then decays by ball_decay; the robot drifts by its own
// velocity (decaying by player_decay) and its body does not turn.
// Spots an opponent could kick (within its kickable area plus one cycle's
// run) or that leave the ball overlapping the robot are skipped.
class KickPlanner {
 public:
  // Plans kicks from `state`, which must outlive the planner: what depends
  // on the state alone (the kick rate, our next positions, the two-kick
  // spots) is worked out once, for every velocity asked of this planner.
  KickPlanner(const BodyModel& model, const State& state);
  // A temporary state would dangle.
  KickPlanner(const BodyModel& model, State&& state) = delete;
  // The best sequence of at most `max_steps` (1 or 2) kicks that gives the
  // ball `velocity`: the fewest kicks that reach it; when none does, the
  // sequence with the highest final speed along its direction (two kicks
  // only if they add at least 0.2 m/cycle). Nothing when the ball is not
  // kickable.
  [[nodiscard]] std::optional<KickSequence> plan(const Eigen::Vector2d& velocity,
                                                 int max_steps = 2) const;

 private:
  // A spot the first of two kicks can put the ball on: the velocity that
  // kick gives the ball (`first`), the same decayed as the ball reaches
  // the spot (`rolling`), and the most the second kick can add there.
  struct Spot {
    Eigen::Vector2d position;
    Eigen::Vector2d first;
    Eigen::Vector2d rolling;
    double accel = 0.0;
  };
  const std::vector<Spot>& spots() const;

  const BodyModel* model_;
  const State* state_;
  // The kick rate now (0: the ball is not kickable) and the acceleration
  // one kick can give.
  double rate_;
  double max_accel_now_;
  // Where we are after this cycle's step and the next one's, and the
  // distance at which the ball touches us.
  Eigen::Vector2d self_next_;
  Eigen::Vector2d self_after_;
  double touching_;
  mutable std::optional<std::vector<Spot>> spots_;
};

}  // namespace hamr::agent::controller::behaviors
