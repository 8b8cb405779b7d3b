#pragma once

#include "agent/controller/behaviors/soccer_behavior.hpp"

namespace hamr::agent::controller::behaviors {

// A shot the shooter considered: where in the goal mouth it aims, the speed
// the kick sequence gives the ball, its kicks, and whether it is safe (no
// opponent, their goalie with its catchable reach, gets to the ball before
// it crosses the goal line).
struct ShotChoice {
  Eigen::Vector2d point{0.0, 0.0};
  double speed = 0.0;
  int steps = 1;
  bool safe = false;
  // Smallest distance from an opponent to the shot's line.
  double clearance = 0.0;
};

// KickTo: kicks the kickable ball towards a target so that it still moves
// at `end_speed` there (BodyModel::first_speed, then KickPlanner's one or
// two kicks). With a target set by the caller it proposes with the caller's
// utility. Without one it shoots (best_shot): of nine points across the
// goal mouth (0.8 m inside the posts), each at the fastest speed the kick
// planner gives in its direction, it prefers a safe one, then the widest
// lane; a safe shot rates 0.97·(1 − ramp(distance, 25 m, 35 m)), an unsafe
// one 0.85·ramp(lane, 0.5 m, 3 m)·(1 − ramp(distance, 18 m, 30 m)). A kick
// that cannot get the ball there (too weak for the distance, or off the
// line because of the ball's own motion) is proposed at 0.7× the utility.
// Declines when the ball is not kickable.
class KickTo : public SoccerBehavior {
 public:
  using SoccerBehavior::SoccerBehavior;

  void set_target(const Eigen::Vector2d& target, double end_speed, double utility);
  // Back to shooting at the goal.
  void clear_target() { target_.reset(); }

  // The shot the robot would take now with the kickable ball; nothing when
  // the ball is not kickable or no kick reaches the goal line.
  [[nodiscard]] static std::optional<ShotChoice> best_shot(const BodyModel& model,
                                                           const State& state);

 protected:
  Vote do_gen_action(const State& state) override;

 private:
  struct Target {
    Eigen::Vector2d point;
    double end_speed = 0.0;
    double utility = 0.0;
  };
  std::optional<Target> target_;
};

// The vote that kicks the ball from where it is to `target`, arriving at
// `end_speed`, with `utility` (0.7× when the kick cannot get it there);
// the empty vote when the ball is not kickable.
[[nodiscard]] Vote kick_vote(const BodyModel& model, const State& state,
                             const Eigen::Vector2d& target, double end_speed, double utility);

}  // namespace hamr::agent::controller::behaviors
