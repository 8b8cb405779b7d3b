#pragma once

#include "agent/controller/behaviors/soccer_behavior.hpp"

namespace hamr::agent::controller::behaviors {

// What a pass behavior chose: the receiver and where the ball goes.
struct PassChoice {
  int receiver = 0;
  Eigen::Vector2d point{0.0, 0.0};
  double utility = 0.0;
};

// The common part of DirectPass, LeadingPass and ThroughPass: for every
// known team-mate within 35 m who is not offside, the subclass names the
// point the ball should reach (receive_point). The ball is kicked (one or
// two kicks, KickPlanner) to arrive there at the subclass's end speed, and
// the pass is raced on the ball's path (first_reach_cycle): the receiver
// (default type, reach 0.2 m short of the kickable area) against every
// opponent (with the age of its estimate as a head start). The margin is
// the cycles the receiver gets there before the first opponent (4 or more
// = safe); the pass is rated base + 0.25·ramp(margin, 0, 4) + 0.25·ramp(gain
// in x of the point, −10 m, 20 m), ×0.3 when an opponent gets
// there first or with him, +0.1 for the Play's preferred ball handler.
// Passes whose ball would roll into our own goal area are never made.
// Declines when the ball is not kickable.
class Pass : public SoccerBehavior {
 public:
  Pass(std::string name, const BodyModel& model, double base_utility, double end_speed);

  // The Play's preferred ball handler (0 = none).
  void set_preferred(int unum) { preferred_ = unum; }
  // The best pass now, or nothing.
  [[nodiscard]] std::optional<PassChoice> choose(const State& state) const;

 protected:
  // Where a pass to a team-mate at `mate` should go; nothing to skip him.
  [[nodiscard]] virtual std::optional<Eigen::Vector2d> receive_point(
      const State& state, const Eigen::Vector2d& mate) const = 0;

  Vote do_gen_action(const State& state) final;

 private:
  double base_utility_;
  double end_speed_;
  int preferred_ = 0;
};

}  // namespace hamr::agent::controller::behaviors
