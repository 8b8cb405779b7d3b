#pragma once

#include "agent/controller/behaviors/soccer_behavior.hpp"

namespace hamr::agent::controller::behaviors {

// GoTo: runs to a target the caller sets (the HLWM's point of interest, an
// injected `goto` task): turn, then dash with the dash model. Proposes with
// the fixed `utility` it was built with until within `tolerance` of the
// target, then declines. Without a target it declines.
class GoTo : public SoccerBehavior {
 public:
  GoTo(std::string name, const BodyModel& model, double utility = 0.5, double tolerance = 1.0);

  void set_target(const Eigen::Vector2d& target) { target_ = target; }
  void clear_target() { target_.reset(); }
  [[nodiscard]] const std::optional<Eigen::Vector2d>& target() const { return target_; }

 protected:
  Vote do_gen_action(const State& state) override;

 private:
  double utility_;
  double tolerance_;
  std::optional<Eigen::Vector2d> target_;
};

}  // namespace hamr::agent::controller::behaviors
