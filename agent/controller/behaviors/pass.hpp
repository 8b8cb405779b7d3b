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
// point the ball should reach (receive_point) and the pass is rated
// base + 0.25·ramp(lane, 1 m, 6 m) + 0.25·ramp(gain in x, −10 m, 20 m),
// halved when an opponent is nearer that point than the receiver, +0.1 for
// the Play's preferred ball handler. The best is kicked there arriving at
// the subclass's end speed. Declines when the ball is not kickable.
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
