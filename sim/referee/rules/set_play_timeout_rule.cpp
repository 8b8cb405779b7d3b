#include "sim/referee/rules/set_play_timeout_rule.hpp"

#include "sim/referee/modes.hpp"
#include "sim/referee/referee.hpp"

namespace hamr::sim::referee::rules {

void SetPlayTimeoutRule::analyse(Referee& referee) {
  const rcss::PlayMode pm = referee.world().play_mode;
  if (!modes::is_free_kick(pm) && !modes::is_goal_kick(pm)) {
    return;
  }
  if (timer_ > -1) {
    --timer_;
  }
  if (timer_ == 0) {
    referee.drop_ball(referee.world().ball.pos);
  }
}

void SetPlayTimeoutRule::on_play_mode_change(Referee& referee, rcss::PlayMode mode) {
  timer_ = modes::is_free_kick(mode) || modes::is_goal_kick(mode)
               ? referee.world().params.drop_ball_time
               : -1;
}

}  // namespace hamr::sim::referee::rules
