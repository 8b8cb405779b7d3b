#pragma once

#include "agent/controller/behaviors/soccer_behavior.hpp"

namespace hamr::agent::controller::behaviors {

// MoveToPosAlongLine: takes up the point on the line from `from` towards
// `to` at `distance` from `from` (e.g. between our goal and the ball, to
// cover the shot). The Sequencer sets the line each cycle. Proposes with
// utility 0.4 until within 1 m of that point.
class MoveToPosAlongLine : public SoccerBehavior {
 public:
  using SoccerBehavior::SoccerBehavior;

  // The point is `distance` from `from` towards `to` (`to` itself when the
  // line is shorter).
  void set_line(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double distance);
  [[nodiscard]] const std::optional<Eigen::Vector2d>& point() const { return point_; }

 protected:
  Vote do_gen_action(const State& state) override;

 private:
  std::optional<Eigen::Vector2d> point_;
};

}  // namespace hamr::agent::controller::behaviors
