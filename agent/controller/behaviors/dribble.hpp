#pragma once

#include "agent/controller/behaviors/soccer_behavior.hpp"

#include <Eigen/Core>

#include <optional>

namespace hamr::agent::controller::behaviors {

// Dribble: one kick that puts the ball a little ahead, where we get it back
// before any opponent (the short dribble of strong RCSS teams: a kick, then
// dashes). Candidates: the seven directions 0°, ±30°, ±60°, ±90° off the
// line to the opponents' goal, each at first speeds 0.6, 0.85 and 1.1
// (a 1-kick velocity the ball's place allows). Each is raced on the ball's
// path after the kick: we (drifting on this cycle, then turning and
// dashing, reach 0.2 m short of the kickable area) against every known
// opponent (with the kick's cycle as head start); it is safe when no
// opponent gets there within a cycle after us. The safe candidate gaining
// most ground towards their goal by the time we have the ball again wins:
// utility 0.45 + 0.25·ramp(gain, 1, 5 m) when it gains 1 m or more, else
// 0.3 (it only keeps the ball: a pass forward first). With none safe, the old 5 m
// kick into the most open direction, at half its rating (0.175 +
// 0.175·ramp(lane, 1, 5) − 0.025 per 30° off the goal line): pass, clear
// or hold first. Declines when the ball is not kickable.
class Dribble : public SoccerBehavior {
 public:
  Dribble(std::string name, const BodyModel& model, double length = 5.0);

  // A dribble kick that is safe by the race above.
  struct Plan {
    Eigen::Vector2d velocity{0.0, 0.0};  // the ball's velocity after the kick
    int cycles = 0;                      // cycles after the kick until we have it
    double gain = 0.0;                   // metres towards their goal by then
  };
  // The best safe dribble; nothing when none is.
  [[nodiscard]] std::optional<Plan> safe_plan(const State& state) const;

 protected:
  Vote do_gen_action(const State& state) override;

 private:
  double length_;
};

}  // namespace hamr::agent::controller::behaviors
