#include "agent/sequencer/play.hpp"

#include <gtest/gtest.h>

namespace hamr::agent::sequencer {
namespace {

using world::PlaySituation;
using world::Possession;

controller::State open_play(Possession possession, double ball_x) {
  controller::State state;
  state.high_level.situation = PlaySituation::PlayOn;
  state.high_level.possession = possession;
  state.ball.position = {ball_x, 0.0};
  state.ball.seen_cycle = 0;
  return state;
}

Play make_play(FormationKind formation, PlayType type) {
  Play play;
  play.formation = formation;
  play.type = type;
  return play;
}

TEST(PlayTest, OpenPlaysEndOnPossessionAndPosition) {
  Play reclaim = make_play(FormationKind::F442, PlayType::ReclaimBall);
  EXPECT_FALSE(reclaim.update_done(open_play(Possession::Them, 0.0)));
  EXPECT_TRUE(reclaim.update_done(open_play(Possession::Us, 0.0)));
  // Once done, stays done.
  EXPECT_TRUE(reclaim.update_done(open_play(Possession::Them, 0.0)));

  Play drive = make_play(FormationKind::F433, PlayType::Drive);
  EXPECT_FALSE(drive.update_done(open_play(Possession::Us, 15.0)));
  EXPECT_TRUE(drive.update_done(open_play(Possession::Us, 21.0)));

  Play scoring = make_play(FormationKind::F244, PlayType::Scoring);
  EXPECT_FALSE(scoring.update_done(open_play(Possession::Us, 15.0)));
  EXPECT_TRUE(scoring.update_done(open_play(Possession::Us, 9.0)));
}

TEST(PlayTest, SetPlaysEndWithTheirPlayMode) {
  Play corner = make_play(FormationKind::F334, PlayType::CornerKickUs);
  controller::State state = open_play(Possession::Us, 50.0);
  state.high_level.situation = PlaySituation::CornerKickUs;
  EXPECT_FALSE(corner.update_done(state));
  state.high_level.situation = PlaySituation::PlayOn;
  EXPECT_TRUE(corner.update_done(state));
}

}  // namespace
}  // namespace hamr::agent::sequencer
