#include "agent/world/high_level_world_model.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "rcss/geometry/angles.hpp"

namespace hamr::agent::world {
namespace {

using rcss::PlayMode;
using rcss::Side;

PlayerEstimate at(double x, double y, bool goalie = false) {
  PlayerEstimate p;
  p.position = {x, y};
  p.seen_cycle = 10;
  p.confidence = 1.0;
  p.goalie = goalie;
  return p;
}

// Robot 6 at the centre facing +x, the ball unknown, nobody else known.
WorldState centre() {
  WorldState s;
  s.cycle = 10;
  s.self_unum = 6;
  s.teammates[5] = at(0.0, 0.0);
  s.play_mode = PlayMode::PlayOn;
  return s;
}

void ball_at(WorldState& s, double x, double y) {
  s.ball.position = {x, y};
  s.ball.seen_cycle = 10;
  s.ball.confidence = 1.0;
}

class HighLevelWorldModelTest : public ::testing::Test {
 protected:
  rcss::params::ServerParams server_;
  std::vector<rcss::params::PlayerType> types_{rcss::params::PlayerType::from_defaults(server_)};
  HighLevelWorldModel hlwm_{server_, types_};
};

TEST_F(HighLevelWorldModelTest, InterceptCyclesFollowTheDashModel) {
  // From rest, full-power dashes accelerate by 100·0.006 = 0.6 and decay by
  // 0.4: covered 0.6, 1.44, 2.376, 3.3504, 4.340, 5.336, 6.334, 7.334,
  // 8.3335, 9.3334 m. A still ball 10 m ahead needs 10 − 1.085 = 8.915 m.
  BallEstimate ball;
  ball.position = {10.0, 0.0};
  ball.seen_cycle = 0;
  const auto facing = hlwm_.intercept({0.0, 0.0}, {0.0, 0.0}, 0.0, types_[0], ball);
  EXPECT_EQ(facing.cycles, 10);
  EXPECT_EQ(facing.point, Eigen::Vector2d(10.0, 0.0));
  // 8.3 m: eight dashes suffice (7.334 ≥ 8.3 − 1.085 = 7.215; seven give 6.334).
  ball.position = {8.3, 0.0};
  EXPECT_EQ(hlwm_.intercept({0.0, 0.0}, {0.0, 0.0}, 0.0, types_[0], ball).cycles, 8);
  // Facing away costs one turn (at rest a turn can do 180°).
  ball.position = {10.0, 0.0};
  EXPECT_EQ(hlwm_.intercept({0.0, 0.0}, {0.0, 0.0}, rcss::geometry::kPi, types_[0], ball).cycles,
            11);
  // Kickable now.
  ball.position = {1.0, 0.0};
  EXPECT_EQ(hlwm_.intercept({0.0, 0.0}, {0.0, 0.0}, 0.0, types_[0], ball).cycles, 0);
  // A ball rolling towards the player at 1 m/cycle meets it sooner: after k
  // cycles it has come (1 − 0.94^k)/0.06, at k = 6 it is at 4.831 and
  // 4.831 − 1.085 = 3.746 ≤ 5.336 (at k = 5: 4.480 > 4.340).
  ball.position = {10.0, 0.0};
  ball.velocity = {-1.0, 0.0};
  EXPECT_EQ(hlwm_.intercept({0.0, 0.0}, {0.0, 0.0}, 0.0, types_[0], ball).cycles, 6);
  // Out of reach within the horizon: it rolls 50 m further, to x = 110.
  ball.position = {60.0, 0.0};
  ball.velocity = {3.0, 0.0};
  EXPECT_EQ(hlwm_.intercept({0.0, 0.0}, {0.0, 0.0}, 0.0, types_[0], ball).cycles,
            HighLevelState::kUnreachable);
}

TEST_F(HighLevelWorldModelTest, PossessionGoesToWhoReachesTheBallFirst) {
  WorldState s = centre();
  EXPECT_EQ(hlwm_.analyse(s).possession, Possession::Nobody);  // ball unknown
  ball_at(s, 10.0, 0.0);
  s.opponents[8] = at(16.0, 0.0);
  // We need 10 cycles; opponent 9, 6 m from the ball, 6 (5.336 ≥ 4.915).
  HighLevelState h = hlwm_.analyse(s);
  EXPECT_EQ(h.fastest_teammate, 6);
  EXPECT_EQ(h.teammate_cycles, 10);
  EXPECT_EQ(h.self_cycles, 10);
  EXPECT_EQ(h.fastest_opponent, 9);
  EXPECT_EQ(h.opponent_cycles, 6);
  EXPECT_EQ(h.possession, Possession::Them);
}

TEST_F(HighLevelWorldModelTest, FastestTeammateAndKickableBall) {
  WorldState s = centre();
  ball_at(s, 10.0, 0.0);
  s.teammates[1] = at(9.5, 0.5);
  s.opponents[3] = at(20.0, 0.0);
  HighLevelState h = hlwm_.analyse(s);
  EXPECT_EQ(h.fastest_teammate, 2);
  EXPECT_EQ(h.teammate_cycles, 0);
  EXPECT_EQ(h.possession, Possession::Us);
  EXPECT_FALSE(h.ball_kickable);
  ball_at(s, 0.5, 0.5);
  h = hlwm_.analyse(s);
  EXPECT_TRUE(h.ball_kickable);
  EXPECT_EQ(h.self_cycles, 0);
  EXPECT_EQ(h.self_intercept, Eigen::Vector2d(0.5, 0.5));
  // Stale estimates do not count.
  ball_at(s, 20.0, 0.5);
  s.opponents[3].confidence = 0.05;
  EXPECT_EQ(hlwm_.analyse(s).fastest_opponent, 0);
  EXPECT_EQ(hlwm_.analyse(s).possession, Possession::Us);
}

// The taker of our set play may not touch the ball again before another
// player has: whoever else reaches it first is the team's fastest.
TEST_F(HighLevelWorldModelTest, ASetPlaysTakerIsNeverTheFastestTeamMate) {
  WorldState s = centre();
  ball_at(s, 3.0, 0.0);
  s.teammates[1] = at(10.0, 0.0);
  s.teammates[2] = at(-6.0, 0.0);
  EXPECT_EQ(hlwm_.analyse(s).fastest_teammate, 6);
  s.set_play_taker = 6;
  HighLevelState h = hlwm_.analyse(s);
  EXPECT_EQ(h.fastest_teammate, 2);
  // It still knows it is nearer.
  EXPECT_LT(h.self_cycles, h.teammate_cycles);
  s.set_play_taker = 2;
  EXPECT_EQ(hlwm_.analyse(s).fastest_teammate, 6);
  // Seen from the taker.
  s.self_unum = 2;
  s.teammates[5] = at(0.0, 0.0);
  EXPECT_EQ(hlwm_.analyse(s).fastest_teammate, 6);
}

TEST_F(HighLevelWorldModelTest, OffsideLineIsTheSecondLastOpponentOrTheBall) {
  WorldState s = centre();
  EXPECT_DOUBLE_EQ(HighLevelWorldModel::offside_line(s), 0.0);
  s.opponents[0] = at(50.0, 0.0, true);
  s.opponents[1] = at(30.0, 5.0);
  s.opponents[2] = at(20.0, -5.0);
  s.opponents[3] = at(-10.0, 0.0);
  EXPECT_DOUBLE_EQ(HighLevelWorldModel::offside_line(s), 30.0);
  ball_at(s, 35.0, 0.0);
  EXPECT_DOUBLE_EQ(HighLevelWorldModel::offside_line(s), 35.0);
  // An unnumbered opponent deeper than number 2 moves the line.
  ball_at(s, 0.0, 0.0);
  s.unknown_opponents.push_back(at(40.0, 0.0));
  EXPECT_DOUBLE_EQ(HighLevelWorldModel::offside_line(s), 40.0);
  // Opponents all in their own half... of our frame: never below 0.
  WorldState back = centre();
  back.opponents[0] = at(-20.0, 0.0);
  back.opponents[1] = at(-30.0, 0.0);
  EXPECT_DOUBLE_EQ(HighLevelWorldModel::offside_line(back), 0.0);
  EXPECT_DOUBLE_EQ(hlwm_.analyse(s).offside_line, 40.0);
}

TEST_F(HighLevelWorldModelTest, DefenseLineAndDeepestAttacker) {
  WorldState s = centre();
  s.teammates[0] = at(-50.0, 0.0, true);
  s.teammates[1] = at(-35.0, 3.0);
  s.teammates[2] = at(-30.0, -3.0);
  EXPECT_DOUBLE_EQ(HighLevelWorldModel::defense_line(s), -35.0);
  ball_at(s, -40.0, 0.0);
  EXPECT_DOUBLE_EQ(HighLevelWorldModel::defense_line(s), -40.0);

  EXPECT_EQ(HighLevelWorldModel::deepest_attacker(s), 0);
  s.opponents[0] = at(-45.0, 0.0, true);  // a goalie never counts
  s.opponents[8] = at(-25.0, 2.0);
  s.opponents[9] = at(-33.0, -2.0);
  s.opponents[10] = at(-40.0, 0.0);
  s.opponents[10].confidence = 0.01;
  EXPECT_EQ(HighLevelWorldModel::deepest_attacker(s), 10);
  EXPECT_EQ(hlwm_.analyse(s).deepest_attacker, 10);
}

TEST_F(HighLevelWorldModelTest, PlaySituationFromEitherSide) {
  struct Case {
    PlayMode mode;
    PlaySituation left;
    PlaySituation right;
  };
  using S = PlaySituation;
  const std::vector<Case> cases{
      {PlayMode::BeforeKickOff, S::BeforeKickOff, S::BeforeKickOff},
      {PlayMode::PlayOn, S::PlayOn, S::PlayOn},
      {PlayMode::DropBall, S::PlayOn, S::PlayOn},
      {PlayMode::TimeOver, S::TimeOver, S::TimeOver},
      {PlayMode::KickOffL, S::KickOffUs, S::KickOffThem},
      {PlayMode::KickOffR, S::KickOffThem, S::KickOffUs},
      {PlayMode::KickInR, S::KickInThem, S::KickInUs},
      {PlayMode::CornerKickL, S::CornerKickUs, S::CornerKickThem},
      {PlayMode::GoalKickR, S::GoalKickThem, S::GoalKickUs},
      {PlayMode::FreeKickL, S::FreeKickUs, S::FreeKickThem},
      {PlayMode::IndirectFreeKickR, S::FreeKickThem, S::FreeKickUs},
      {PlayMode::GoalL, S::GoalUs, S::GoalThem},
      {PlayMode::PenaltyReadyR, S::PenaltyThem, S::PenaltyUs},
      {PlayMode::PenaltyTakenL, S::PenaltyUs, S::PenaltyThem},
      // Infringements name the offender: the other side's free kick.
      {PlayMode::OffsideL, S::FreeKickThem, S::FreeKickUs},
      {PlayMode::FoulChargeR, S::FreeKickUs, S::FreeKickThem},
      {PlayMode::BackPassL, S::FreeKickThem, S::FreeKickUs},
      {PlayMode::CatchFaultR, S::FreeKickUs, S::FreeKickThem},
      {PlayMode::IllegalDefenseL, S::FreeKickThem, S::FreeKickUs},
  };
  for (const Case& c : cases) {
    EXPECT_EQ(HighLevelWorldModel::situation(c.mode, Side::Left), c.left)
        << rcss::to_string(c.mode);
    EXPECT_EQ(HighLevelWorldModel::situation(c.mode, Side::Right), c.right)
        << rcss::to_string(c.mode);
  }
  EXPECT_EQ(to_string(S::CornerKickThem), "corner_kick_them");
  WorldState s = centre();
  s.side = Side::Right;
  s.play_mode = PlayMode::GoalKickR;
  EXPECT_EQ(hlwm_.analyse(s).situation, S::GoalKickUs);
}

}  // namespace
// analyse() works out one dash model per player type and the ball's path
// once, and shares them between the players it asks about: each answer must
// still be the one intercept() gives that player alone, whatever its type,
// and a new ball must give new answers.
TEST(HighLevelWorldModelSharing, AnalyseAnswersAsInterceptDoesForEachTypeAndBall) {
  const rcss::params::ServerParams server;
  rcss::params::PlayerType slow = rcss::params::PlayerType::from_defaults(server);
  rcss::params::PlayerType fast = slow;
  fast.id = 1;
  fast.player_speed_max = 1.2;
  fast.dash_power_rate = 0.008;
  fast.kickable_margin = 0.9;
  const std::vector<rcss::params::PlayerType> types{slow, fast};
  const HighLevelWorldModel hlwm(server, types);

  // Team-mate 2 (fast) and opponent 4 (slow) from the same spot: only the
  // type tells them apart. Self (slow) is far off; every other player is
  // unknown.
  WorldState s = centre();
  s.teammates[5] = at(40.0, -30.0);
  s.teammates[1] = at(-20.0, 5.0);
  s.teammates[1].type = 1;
  s.teammates[1].body_deg = 90.0;
  s.opponents[3] = at(-20.0, 5.0);
  ball_at(s, 10.0, 0.0);
  s.ball.velocity = {-1.5, 0.2};

  const auto alone = [&](const PlayerEstimate& p, const rcss::params::PlayerType& type,
                         std::optional<double> body) {
    return hlwm.intercept(p.position, p.velocity, body, type, s.ball).cycles;
  };
  for (const Eigen::Vector2d& velocity :
       {Eigen::Vector2d(-1.5, 0.2), Eigen::Vector2d(0.3, 0.6)}) {
    s.ball.velocity = velocity;
    const HighLevelState h = hlwm.analyse(s);
    const int mate = alone(s.teammates[1], fast, rcss::geometry::deg_to_rad(90.0));
    const int opponent = alone(s.opponents[3], slow, std::nullopt);
    EXPECT_EQ(h.self_cycles, alone(s.teammates[5], slow, 0.0));
    EXPECT_LT(mate, h.self_cycles);
    EXPECT_EQ(h.fastest_teammate, 2);
    EXPECT_EQ(h.teammate_cycles, mate);
    EXPECT_EQ(h.opponent_cycles, opponent);
    // The fast type really is faster: a shared model of the wrong type
    // would have made these equal.
    EXPECT_LT(alone(s.opponents[3], fast, std::nullopt), opponent);
  }
  // A moving ball's answers differ from a still one's (the path is the
  // ball's, not left over from the analysis before).
  const int rolling = hlwm.analyse(s).opponent_cycles;
  s.ball.velocity = {0.0, 0.0};
  EXPECT_NE(hlwm.analyse(s).opponent_cycles, rolling);
  EXPECT_EQ(hlwm.analyse(s).opponent_cycles, alone(s.opponents[3], slow, std::nullopt));
}

}  // namespace hamr::agent::world

namespace hamr::agent::world {
namespace {

// analyse() asks each team-mate and opponent only whether he beats the
// team's best so far (intercept's give_up): the answers are the minimum
// over the players asked alone, whatever order the faster ones come in.
TEST(HighLevelWorldModelSharing, AGivenUpSearchChangesNoAnswer) {
  const rcss::params::ServerParams server;
  const auto type = rcss::params::PlayerType::from_defaults(server);
  const std::vector<rcss::params::PlayerType> types{type};
  const HighLevelWorldModel hlwm(server, types);
  WorldState s = centre();
  ball_at(s, 0.0, 0.0);
  s.ball.velocity = {0.8, 0.4};
  s.teammates[5] = at(-30.0, 0.0);
  const std::array<Eigen::Vector2d, 4> spots = {
      Eigen::Vector2d(25.0, 10.0), Eigen::Vector2d(8.0, 2.0), Eigen::Vector2d(-12.0, 6.0),
      Eigen::Vector2d(3.0, 1.0)};
  const auto alone = [&](const Eigen::Vector2d& from) {
    return hlwm.intercept(from, Eigen::Vector2d::Zero(), std::nullopt, type, s.ball).cycles;
  };
  int fastest_opponent = HighLevelState::kUnreachable;
  int fastest_mate = HighLevelState::kUnreachable;
  for (std::size_t i = 0; i < spots.size(); ++i) {
    const Eigen::Vector2d mirrored(-spots[i].x(), spots[i].y());
    s.opponents[i + 1] = at(spots[i].x(), spots[i].y());
    s.teammates[i + 1] = at(mirrored.x(), mirrored.y());
    fastest_opponent = std::min(fastest_opponent, alone(spots[i]));
    fastest_mate = std::min(fastest_mate, alone(mirrored));
  }
  const HighLevelState h = hlwm.analyse(s);
  EXPECT_EQ(h.opponent_cycles, fastest_opponent);
  EXPECT_EQ(h.fastest_opponent, 5);
  EXPECT_EQ(h.teammate_cycles, fastest_mate);
  // Team-mate 4's mirrored spot, (12, 6), is ahead of the ball.
  EXPECT_EQ(h.fastest_teammate, 4);

  // give_up: a player who needs c cycles is unreachable when the search
  // stops at c, and found when it stops one later.
  const auto dash = hlwm.dash_model(type);
  const auto path = hlwm.ball_path(s.ball);
  const auto needs = [&](int give_up) {
    return hlwm.intercept(spots[1], Eigen::Vector2d::Zero(), std::nullopt, type, dash, path,
                          give_up)
        .cycles;
  };
  const int c = needs(HighLevelState::kUnreachable);
  ASSERT_GT(c, 1);
  EXPECT_EQ(needs(c), HighLevelState::kUnreachable);
  EXPECT_EQ(needs(c + 1), c);
}

}  // namespace
}  // namespace hamr::agent::world
