#include "agent/sequencer/play.hpp"

namespace hamr::agent::sequencer {

namespace {

constexpr double kScoringStartX = 20.0;
constexpr double kScoringEndX = 10.0;

}  // namespace

bool Play::update_done(const controller::State& state) {
  if (done) {
    return true;
  }
  const auto possession = state.high_level.possession;
  const double ball_x = state.ball.position.x();
  switch (type) {
    case PlayType::ReclaimBall:
    case PlayType::Trap:
      done = possession == world::Possession::Us;
      break;
    case PlayType::Drive:
      done = possession == world::Possession::Them || ball_x > kScoringStartX;
      break;
    case PlayType::Scoring:
      done = possession == world::Possession::Them || ball_x < kScoringEndX;
      break;
    default:
      done = set_play_for(state) != type;
      break;
  }
  return done;
}

}  // namespace hamr::agent::sequencer
