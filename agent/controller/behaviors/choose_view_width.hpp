#pragma once

#include "agent/controller/behaviors/soccer_behavior.hpp"
#include "rcss/commands/view_mode.hpp"

namespace hamr::agent::controller::behaviors {

// ChooseViewWidth (view channel): the view the situation needs, in the
// synch-see timing of v18+ servers, where a narrow cone (60°) is seen every
// cycle, a normal one (120°) every second and a wide one (180°) every third
// (the width choice of librcsc/HELIOS base's tactical view, written anew).
// Near the ball a see a cycle old decides contests, kicks and tackles, so
// the width follows the distance to where the ball will first be played
// (the ball after the fewest cycles anyone needs to reach it): narrow within
// 20 m — normal when it is more than 10 m off and nobody else is within 5 m
// of it — normal to 40 m, wide beyond, and wide while the ball is unknown or
// before the kick-off. Utility 0.5; declines when the width is already the
// one wanted, so change_view is sent only on a change.
class ChooseViewWidth : public SoccerBehavior {
 public:
  using SoccerBehavior::SoccerBehavior;

  // The width wanted in `state`.
  [[nodiscard]] rcss::commands::ViewWidth wanted(const State& state) const;

 protected:
  Vote do_gen_action(const State& state) override;
};

}  // namespace hamr::agent::controller::behaviors
