#pragma once

#include "agent/controller/behaviors/soccer_behavior.hpp"

namespace hamr::agent::controller::behaviors {

// SearchBall: when the ball has not been seen for `stale_cycles` cycles (or
// never), turns the body by one view width (visible_angle) per cycle until
// it is seen again. Utility 1.0 when the ball was never seen, otherwise
// 0.9·ramp(age, stale_cycles, 3·stale_cycles) with a floor of 0.3.
class SearchBall : public SoccerBehavior {
 public:
  SearchBall(std::string name, const BodyModel& model, int stale_cycles = 3);

 protected:
  Vote do_gen_action(const State& state) override;

 private:
  int stale_cycles_;
};

}  // namespace hamr::agent::controller::behaviors
