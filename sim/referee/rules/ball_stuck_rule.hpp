#pragma once

#include <Eigen/Core>

#include "sim/referee/rule.hpp"

namespace hamr::sim::referee::rules {

// Drop ball when the ball stays within ball_stuck_area of one point for
// drop_ball_time cycles of play_on (rcssserver BallStuckRef).
class BallStuckRule final : public Rule {
 public:
  void analyse(Referee& referee) override;

 private:
  Eigen::Vector2d last_pos_ = Eigen::Vector2d::Zero();
  int cycles_ = 0;
};

}  // namespace hamr::sim::referee::rules
