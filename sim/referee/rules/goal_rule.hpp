#pragma once

#include <Eigen/Core>

#include "rcss/play_mode.hpp"
#include "sim/referee/rule.hpp"

namespace hamr::sim::referee::rules {

// Goals (rcssserver TouchRef): the ball crossing a goal line between the
// posts scores (not straight from an indirect free kick, not while the
// opposing goalie holds it): goal_x_N, goal_x for 50 cycles, then kick_off
// for the conceding side with players back in their halves; with golden_goal
// a goal in extra time ends the match.
class GoalRule final : public Rule {
 public:
  void on_kick(Referee& referee, const world::Player& kicker) override;
  void on_tackle(Referee& referee, const world::Player& tackler, bool foul) override;
  void on_touch(Referee& referee, const world::Player& player) override;
  void analyse(Referee& referee) override;
  void on_play_mode_change(Referee& referee, rcss::PlayMode mode) override;

 private:
  bool check_goal(Referee& referee);
  void note_touch(rcss::PlayMode mode, const world::Player& player);

  Eigen::Vector2d prev_ball_ = Eigen::Vector2d::Zero();
  int after_goal_ = 0;
  bool indirect_ = false;  // indirect free kick not yet touched by a second player
  const world::Player* indirect_kicker_ = nullptr;
};

}  // namespace hamr::sim::referee::rules
