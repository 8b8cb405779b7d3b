#include "sim/referee/rules/ball_stuck_rule.hpp"

#include "sim/referee/referee.hpp"

namespace hamr::sim::referee::rules {

void BallStuckRule::analyse(Referee& referee) {
  const world::World& world = referee.world();
  const rcss::params::ServerParams& p = world.params;
  if (p.ball_stuck_area <= 0.0 || p.drop_ball_time <= 0) {
    return;
  }
  const Eigen::Vector2d ball = world.ball.pos;
  if (world.play_mode != rcss::PlayMode::PlayOn ||
      (ball - last_pos_).squaredNorm() > p.ball_stuck_area * p.ball_stuck_area) {
    last_pos_ = ball;
    cycles_ = 0;
    return;
  }
  if (++cycles_ >= p.drop_ball_time) {
    last_pos_ = ball;
    cycles_ = 0;
    referee.drop_ball(ball);
  }
}

}  // namespace hamr::sim::referee::rules
