#include "rcss/play_mode.hpp"

#include <gtest/gtest.h>

namespace hamr::rcss {
namespace {

void expect_side(PlayMode mode, Side side, ModeRole role) {
  const auto named = mode_side(mode);
  ASSERT_TRUE(named.has_value()) << to_string(mode);
  EXPECT_EQ(named->side, side) << to_string(mode);
  EXPECT_EQ(named->role, role) << to_string(mode);
}

TEST(PlayModeTest, ModesWithoutSuffixNameNoSide) {
  for (PlayMode mode : {PlayMode::Null, PlayMode::BeforeKickOff, PlayMode::TimeOver,
                        PlayMode::PlayOn, PlayMode::DropBall, PlayMode::FirstHalfOver,
                        PlayMode::Pause, PlayMode::HumanJudge}) {
    EXPECT_FALSE(mode_side(mode).has_value()) << to_string(mode);
  }
}

TEST(PlayModeTest, SetPlaysNameTheTaker) {
  for (PlayMode mode : {PlayMode::KickOffL, PlayMode::KickInL, PlayMode::FreeKickL,
                        PlayMode::CornerKickL, PlayMode::GoalKickL, PlayMode::PenaltyKickL,
                        PlayMode::IndirectFreeKickL, PlayMode::PenaltySetupL,
                        PlayMode::PenaltyReadyL, PlayMode::PenaltyTakenL}) {
    expect_side(mode, Side::Left, ModeRole::Taker);
  }
  expect_side(PlayMode::KickOffR, Side::Right, ModeRole::Taker);
  expect_side(PlayMode::IndirectFreeKickR, Side::Right, ModeRole::Taker);
  expect_side(PlayMode::PenaltyTakenR, Side::Right, ModeRole::Taker);
}

TEST(PlayModeTest, InfringementsNameTheOffender) {
  for (PlayMode mode : {PlayMode::OffsideR, PlayMode::FoulChargeR, PlayMode::FoulPushR,
                        PlayMode::FoulMultipleAttackR, PlayMode::FoulBallOutR,
                        PlayMode::BackPassR, PlayMode::FreeKickFaultR, PlayMode::CatchFaultR,
                        PlayMode::IllegalDefenseR}) {
    expect_side(mode, Side::Right, ModeRole::Offender);
  }
  expect_side(PlayMode::OffsideL, Side::Left, ModeRole::Offender);
  expect_side(PlayMode::IllegalDefenseL, Side::Left, ModeRole::Offender);
}

TEST(PlayModeTest, GoalsNameTheScorerAndPenaltyOutcomesTheKicker) {
  expect_side(PlayMode::GoalL, Side::Left, ModeRole::Scorer);
  expect_side(PlayMode::GoalR, Side::Right, ModeRole::Scorer);
  expect_side(PlayMode::PenaltyMissL, Side::Left, ModeRole::Kicker);
  expect_side(PlayMode::PenaltyScoreR, Side::Right, ModeRole::Kicker);
}

// Every mode whose wire name ends in _l or _r names that side, and no other.
TEST(PlayModeTest, SideMatchesWireSuffix) {
  for (int i = 0; i < kPlayModeCount; ++i) {
    const auto mode = static_cast<PlayMode>(i);
    const std::string_view name = to_string(mode);
    const auto named = mode_side(mode);
    if (name.ends_with("_l")) {
      ASSERT_TRUE(named.has_value()) << name;
      EXPECT_EQ(named->side, Side::Left) << name;
    } else if (name.ends_with("_r")) {
      ASSERT_TRUE(named.has_value()) << name;
      EXPECT_EQ(named->side, Side::Right) << name;
    } else {
      EXPECT_FALSE(named.has_value()) << name;
    }
  }
}

}  // namespace
}  // namespace hamr::rcss
