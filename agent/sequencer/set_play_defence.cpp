#include "agent/sequencer/set_play_defence.hpp"

#include "agent/controller/behaviors/situation.hpp"

#include <algorithm>
#include <vector>

namespace hamr::agent::sequencer {

namespace beh = controller::behaviors;

Eigen::Vector2d SetPlayDefence::clear_of(const Eigen::Vector2d& ball, const Eigen::Vector2d& at) {
  const Eigen::Vector2d away = at - ball;
  if (away.norm() >= kClearance) {
    return at;
  }
  const Eigen::Vector2d direction =
      away.norm() > 1e-6 ? Eigen::Vector2d(away.normalized()) : Eigen::Vector2d(-1.0, 0.0);
  return ball + direction * kClearance;
}

Eigen::Vector2d SetPlayDefence::mark_spot(const Eigen::Vector2d& opponent, const Eigen::Vector2d& ball) {
  const Eigen::Vector2d to_goal = beh::our_goal() - opponent;
  const Eigen::Vector2d to_ball = ball - opponent;
  Eigen::Vector2d direction = Eigen::Vector2d::Zero();
  if (to_goal.norm() > 1e-6) {
    direction += to_goal.normalized();
  }
  if (to_ball.norm() > 1e-6) {
    direction += to_ball.normalized();
  }
  if (direction.norm() < 1e-6) {
    direction = to_goal.norm() > 1e-6 ? Eigen::Vector2d(to_goal.normalized()) : Eigen::Vector2d(-1.0, 0.0);
  }
  return clear_of(ball, opponent + direction.normalized() * kMarkDistance);
}

std::array<SetPlayDuty, 11> SetPlayDefence::assign(const controller::State& state,
                                                   const std::array<Eigen::Vector2d, 11>& homes) {
  std::array<SetPlayDuty, 11> duties{};
  for (std::size_t i = 0; i < duties.size(); ++i) {
    duties[i].spot = homes[i];
  }
  if (!state.ball.known()) {
    return duties;
  }
  const Eigen::Vector2d ball = state.ball.position;
  std::array<bool, 11> busy{};
  busy[0] = true;  // the goalie keeps goal
  // The free field player whose home is nearest `point` (0 when none).
  const auto nearest_free = [&](const Eigen::Vector2d& point) {
    std::size_t best = 0;
    double best_distance = 1e9;
    for (std::size_t i = 1; i < homes.size(); ++i) {
      const double distance = (homes[i] - point).norm();
      if (!busy[i] && distance < best_distance) {
        best = i;
        best_distance = distance;
      }
    }
    return best;
  };
  if ((ball - beh::our_goal()).norm() <= kWallRange) {
    const Eigen::Vector2d to_goal = beh::our_goal() - ball;
    const Eigen::Vector2d wall =
        to_goal.norm() > 1e-6 ? Eigen::Vector2d(ball + to_goal.normalized() * kClearance) : ball;
    if (const std::size_t i = nearest_free(wall); i != 0) {
      busy[i] = true;
      duties[i] = SetPlayDuty{SetPlayDuty::Kind::Wall, 0, wall};
    }
  }
  // The kicker, the opponent nearest the ball, is nobody's to mark.
  int taker = 0;
  (void)beh::nearest_opponent(state, ball, &taker);
  struct Threat {
    int unum;
    Eigen::Vector2d position;
  };
  std::vector<Threat> threats;
  for (std::size_t i = 0; i < state.opponents.size(); ++i) {
    const auto& opponent = state.opponents[i];
    const int unum = static_cast<int>(i) + 1;
    if (!opponent.known() || unum == taker || state.cycle - opponent.seen_cycle > kMaxAge) {
      continue;
    }
    if ((opponent.position - beh::our_goal()).norm() <= kThreatRange ||
        (opponent.position - ball).norm() <= kThreatRange) {
      threats.push_back({unum, opponent.position});
    }
  }
  std::stable_sort(threats.begin(), threats.end(), [](const Threat& a, const Threat& b) {
    return (a.position - beh::our_goal()).norm() < (b.position - beh::our_goal()).norm();
  });
  for (const Threat& threat : threats) {
    const Eigen::Vector2d spot = mark_spot(threat.position, ball);
    const std::size_t i = nearest_free(spot);
    if (i == 0) {
      break;
    }
    busy[i] = true;
    duties[i] = SetPlayDuty{SetPlayDuty::Kind::Mark, threat.unum, spot};
  }
  return duties;
}

}  // namespace hamr::agent::sequencer
