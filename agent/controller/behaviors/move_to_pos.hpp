#pragma once

#include "agent/controller/behaviors/soccer_behavior.hpp"

namespace hamr::agent::controller::behaviors {

// MoveToPos: returns to the robot's home position in the current formation
// (set by the Sequencer each cycle). Utility grows with the distance from
// home: 0.2 + 0.3·ramp(distance, 1 m, 20 m); declines within 1 m plus a
// tenth of the distance to the ball (at most 4 m: far from play a home need
// not be held exactly, and every dash drains the stamina capacity). Dashes at
// no more than the stamina-saving `max_power` unless the robot is more than
// 10 m out, and never more than BodyModel::sustainable_power.
class MoveToPos : public SoccerBehavior {
 public:
  MoveToPos(std::string name, const BodyModel& model, double max_power = 60.0);

  void set_home(const Eigen::Vector2d& home) { home_ = home; }
  [[nodiscard]] const std::optional<Eigen::Vector2d>& home() const { return home_; }

 protected:
  Vote do_gen_action(const State& state) override;

 private:
  double max_power_;
  std::optional<Eigen::Vector2d> home_;
};

}  // namespace hamr::agent::controller::behaviors
