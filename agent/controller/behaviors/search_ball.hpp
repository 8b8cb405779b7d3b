#pragma once

#include "agent/controller/behaviors/soccer_behavior.hpp"

namespace hamr::agent::controller::behaviors {

// SearchBall: when the ball has not been seen for `stale_cycles` cycles (or
// never), turns the body by ½·visible_angle (less 12%, so that sees
// overlap: 39.6°) per cycle until it is seen again: in every view mode of
// the server the cone's width is at least that much per cycle between two
// sees (synch see narrow/normal/wide:
// ⅔/4⁄3/2·visible_angle every 1/2/3 cycles; async ½/1/2·visible_angle
// every 75/150/300 ms, which with turns at cycle boundaries may leave up to
// 1/2/3 cycles between sees), so consecutive sees leave no gap. One view
// width a cycle (90°) left two 60° gaps with synch see's normal view (120°
// every second cycle), where a ball was never found. Utility 1.0 when the
// ball was never seen, otherwise 0.9·ramp(age, stale_cycles,
// 3·stale_cycles) with a floor of 0.3.
class SearchBall : public SoccerBehavior {
 public:
  SearchBall(std::string name, const BodyModel& model, int stale_cycles = 3);

  // The body turn of one cycle of the search (degrees).
  [[nodiscard]] double sweep_step_deg() const;

 protected:
  Vote do_gen_action(const State& state) override;

 private:
  int stale_cycles_;
};

}  // namespace hamr::agent::controller::behaviors
