#pragma once

#include "agent/controller/behaviors/soccer_behavior.hpp"

namespace hamr::agent::controller::behaviors {

// KickTo: kicks the kickable ball towards a target so that it still moves
// at `end_speed` there (BodyModel::first_speed, then the kick model for the
// power and direction). With a target set by the caller it proposes with the
// caller's utility. Without one it shoots: it aims at the point of the
// opponents' goal mouth with the widest lane and rates the shot
// 0.95·ramp(lane, 0.5 m, 3 m)·(1 − ramp(distance, 20 m, 35 m)), end speed
// ball_speed_max. A kick that cannot get the ball there (too weak for the
// distance, or off the line because of the ball's own motion) is proposed
// at 0.7× the utility. Declines when the ball is not kickable.
class KickTo : public SoccerBehavior {
 public:
  using SoccerBehavior::SoccerBehavior;

  void set_target(const Eigen::Vector2d& target, double end_speed, double utility);
  // Back to shooting at the goal.
  void clear_target() { target_.reset(); }

  // The goal-mouth point a shot from `from` would aim at (the widest lane)
  // and that lane's clearance.
  [[nodiscard]] static std::pair<Eigen::Vector2d, double> best_shot(
      const State& state, const rcss::params::ServerParams& server, const Eigen::Vector2d& from);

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
