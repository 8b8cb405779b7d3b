#include "agent/sequencer/sequencer.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "tests/agent/controller/behaviors/crafted_state.hpp"

namespace hamr::agent::sequencer {
namespace {

using controller::State;
using controller::behaviors::testing::crafted_state;
using controller::behaviors::testing::default_model;
using controller::behaviors::testing::put_opponent;
using controller::behaviors::testing::put_teammate;
using world::PlaySituation;
using world::Possession;
using Names = std::vector<std::string>;

Play make_play(PlayType type, FormationKind formation, int handler = 0) {
  Play play;
  play.type = type;
  play.formation = formation;
  play.preferred_handler = handler;
  return play;
}

// Open play: we are number 7 at `self` facing +x, ball at `ball`, team-mate
// 9 is fastest to it unless `fastest`.
State open_state(const Eigen::Vector2d& self, const Eigen::Vector2d& ball, Possession possession,
                 bool fastest = false) {
  State state = crafted_state(self, 0.0, ball);
  state.high_level.situation = PlaySituation::PlayOn;
  state.high_level.possession = possession;
  state.high_level.fastest_teammate = fastest ? 7 : 9;
  state.high_level.self_cycles = fastest ? 3 : 40;
  state.high_level.teammate_cycles = 3;
  return state;
}

const Names kAlways = {"turn_neck_to_object", "scan_field", "choose_view_width",
                        "align_neck_with_body", "search_ball"};

Names with_always(const Names& rest) {
  Names names = kAlways;
  names.insert(names.end(), rest.begin(), rest.end());
  return names;
}

TEST(SequencerTest, NothingToRunWithoutAPlay) {
  Sequencer sequencer(default_model());
  const State state = open_state({0, 0}, {10, 0}, Possession::Us);
  EXPECT_EQ(sequencer.check(state), ReplanReason::NoPlay);
  EXPECT_EQ(sequencer.run_play(state).utility, 0.0);
}

TEST(SequencerTest, BeforeKickOffTeleportsToTheKickoffFormation) {
  Sequencer sequencer(default_model());
  // Before the referee names the kicker every team waits as the other one.
  sequencer.set_play(make_play(PlayType::KickoffThem, FormationKind::Kickoff));
  State state = crafted_state({-30, 20}, 0.0, {0, 0});
  state.play_mode = rcss::PlayMode::BeforeKickOff;
  state.high_level.situation = PlaySituation::BeforeKickOff;
  EXPECT_FALSE(sequencer.check(state));
  const auto vote = sequencer.run_play(state);
  EXPECT_EQ(sequencer.candidate_names(), with_always({"teleport_to_pos"}));
  ASSERT_TRUE(vote.action.body);
  EXPECT_EQ(std::get<rcss::commands::Move>(*vote.action.body), (rcss::commands::Move{-20, 8}));
}

TEST(SequencerTest, WithTheBallTheKickingBehaviorsCompete) {
  Sequencer sequencer(default_model());
  sequencer.set_play(make_play(PlayType::Drive, FormationKind::F433));
  State state = open_state({0, 0}, {0.5, 0}, Possession::Us, true);
  static_cast<void>(sequencer.run_play(state));
  EXPECT_EQ(sequencer.candidate_names(),
            with_always({"kick_to", "direct_pass", "leading_pass", "through_pass", "clear_ball",
                         "dribble", "outplay_opponent", "kick_ball_close_to_body",
                         "freeze_ball", "hold_ball"}));
  // Drive favours carrying the ball: the open dribble (0.7 × 1.2) wins.
  const auto* winner = sequencer.root().last_arbitration().source(controller::Channel::Body);
  ASSERT_NE(winner, nullptr);
  EXPECT_EQ(winner->name(), "dribble");
}

TEST(SequencerTest, WithTheBallOursTheForwardsRunAheadOfItAndTheMidfieldFollows) {
  Sequencer sequencer(default_model());
  sequencer.set_play(make_play(PlayType::Drive, FormationKind::F433));
  // The ball at x = 20, their second-deepest player (the offside line) at 35.
  State state = open_state({0, 0}, {20, 0}, Possession::Us);
  put_opponent(state, 1, {50, 0});
  put_opponent(state, 2, {35, 5});
  // 4-3-3's centre forward (7, 0) and winger (5, −20): 10 m ahead of the
  // ball, where the formation's shift alone puts them at 17 and 15.
  EXPECT_NEAR(sequencer.home(state, 10).x(), 30.0, 1e-12);
  EXPECT_NEAR(sequencer.home(state, 9).x(), 30.0, 1e-12);
  EXPECT_NEAR(sequencer.home(state, 9).y(), -20.0, 1e-12);
  // The centre midfielder (−20, 0) 6 m behind the ball, not 30; the back
  // line keeps the formation's place.
  EXPECT_NEAR(sequencer.home(state, 7).x(), 14.0, 1e-12);
  EXPECT_NEAR(sequencer.home(state, 3).x(), -28.0, 1e-12);
  // Never past the offside line: with it at 25 the forwards stop at 24.
  put_opponent(state, 2, {25, 5});
  EXPECT_NEAR(sequencer.home(state, 10).x(), 24.0, 1e-12);
  // Without the ball the formation's shift alone.
  sequencer.set_play(make_play(PlayType::ReclaimBall, FormationKind::F433));
  EXPECT_NEAR(sequencer.home(state, 10).x(), 17.0, 1e-12);
  EXPECT_NEAR(sequencer.home(state, 7).x(), -10.0, 1e-12);
}

TEST(SequencerTest, DefendingWithoutBeingFastest) {
  Sequencer sequencer(default_model());
  sequencer.set_play(make_play(PlayType::ReclaimBall, FormationKind::F442));
  State state = open_state({-10, 0}, {20, 0}, Possession::Them);
  static_cast<void>(sequencer.run_play(state));
  EXPECT_EQ(sequencer.candidate_names(),
            with_always({"intercept_close", "tackle", "mark", "intercept_scoring_attempt",
                         "move_to_pos"}));
  // The fastest team-mate (or a presser within 3 cycles) also intercepts.
  state.high_level.self_cycles = 5;
  static_cast<void>(sequencer.run_play(state));
  EXPECT_EQ(sequencer.candidate_names(),
            with_always({"intercept_close", "intercept", "block_ball_holder", "tackle", "mark",
                         "intercept_scoring_attempt", "move_to_pos"}));
}

TEST(SequencerTest, AContenderWithinTwoCyclesOfTheFastestAndBeforeTheOpponentsChasesToo) {
  // The receiver of a pass may name another team-mate fastest: within 2
  // cycles of him he goes for the ball all the same, unless an opponent
  // gets there first.
  Sequencer sequencer(default_model());
  sequencer.set_play(make_play(PlayType::Drive, FormationKind::F433));
  State state = open_state({-10, 0}, {0, 0}, Possession::Us);
  state.high_level.opponent_cycles = 8;
  const Names chasing = with_always({"intercept_close", "intercept", "block_ball_holder",
                                     "move_to_pos"});
  state.high_level.self_cycles = 5;
  static_cast<void>(sequencer.run_play(state));
  EXPECT_EQ(sequencer.candidate_names(), chasing);
  state.high_level.self_cycles = 6;
  static_cast<void>(sequencer.run_play(state));
  EXPECT_EQ(sequencer.candidate_names(), with_always({"intercept_close", "move_to_pos"}));
  state.high_level.self_cycles = 5;
  state.high_level.opponent_cycles = 5;
  static_cast<void>(sequencer.run_play(state));
  EXPECT_EQ(sequencer.candidate_names(), with_always({"intercept_close", "move_to_pos"}));
}

TEST(SequencerTest, DefendersHoldTheBackLineWhenTheBallIsInOurHalf) {
  Sequencer sequencer(default_model());
  sequencer.set_play(make_play(PlayType::ReclaimBall, FormationKind::F442));
  State state = open_state({-30, 0}, {-20, 10}, Possession::Them);
  state.self_unum = 3;
  put_teammate(state, 3, {-30, 0});
  static_cast<void>(sequencer.run_play(state));
  // No cover point on the ball's line to our goal (the back four met on
  // it): home is the back line's spot.
  EXPECT_EQ(sequencer.candidate_names(),
            with_always({"intercept_close", "tackle", "mark", "intercept_scoring_attempt",
                         "move_to_pos"}));
  for (int unum = 2; unum <= 4; ++unum) {
    EXPECT_DOUBLE_EQ(sequencer.home(state, unum + 1).x(), sequencer.home(state, unum).x());
    EXPECT_GE(sequencer.home(state, unum + 1).y() - sequencer.home(state, unum).y(), 8.0);
  }
}

TEST(SequencerTest, TheSecondNearestTheBallBlocksTooNearOurGoal) {
  Sequencer sequencer(default_model());
  sequencer.set_play(make_play(PlayType::ReclaimBall, FormationKind::F442));
  const auto blocks = [&](const State& state) {
    static_cast<void>(sequencer.run_play(state));
    const auto names = sequencer.candidate_names();
    return std::find(names.begin(), names.end(), "block_ball_holder") != names.end();
  };
  // An opponent has the ball 23 m from our goal; team-mate 2 is nearer
  // it and chases, we (3, not the fastest) are the second nearest: we
  // block too.
  State state = open_state({-36, 5}, {-30, 0}, Possession::Them);
  state.self_unum = 3;
  state.teammates[6].seen_cycle = -1;
  put_teammate(state, 3, {-36, 5});
  put_teammate(state, 2, {-32, 1});
  put_opponent(state, 9, {-29.5, 0});
  EXPECT_TRUE(blocks(state));
  // A third: not.
  put_teammate(state, 4, {-33, -2});
  EXPECT_FALSE(blocks(state));
  // The second again, but the ball loose (nobody controls it), or held
  // 35 m from our goal: not.
  state.teammates[3].seen_cycle = -1;
  EXPECT_TRUE(blocks(state));
  put_opponent(state, 9, {-26, 0});
  EXPECT_FALSE(blocks(state));
  state.ball.position = {-18, 0};
  put_opponent(state, 9, {-17.5, 0});
  EXPECT_FALSE(blocks(state));
}

TEST(SequencerTest, OpenPlayMarksOnlyAnOpponentInTheRobotsZone) {
  Sequencer sequencer(default_model());
  sequencer.set_play(make_play(PlayType::ReclaimBall, FormationKind::F442));
  // Defender 3 with the ball deep in our half: home (−46, −12); his man
  // 5 m from it is marked, one upfield at (−13, 1) is left to others.
  State state = open_state({-40, -8}, {-40, -10}, Possession::Them);
  state.self_unum = 3;
  put_teammate(state, 3, {-40, -8});
  sequencer.set_mark(9);
  put_opponent(state, 9, {-43, -8});
  static_cast<void>(sequencer.run_play(state));
  const auto with_mark = sequencer.candidate_names();
  EXPECT_NE(std::find(with_mark.begin(), with_mark.end(), "mark"), with_mark.end());
  put_opponent(state, 9, {-13, 1});
  static_cast<void>(sequencer.run_play(state));
  const auto without = sequencer.candidate_names();
  EXPECT_EQ(std::find(without.begin(), without.end(), "mark"), without.end());
}

TEST(SequencerTest, GoalieKeepsGoal) {
  Sequencer sequencer(default_model());
  sequencer.set_play(make_play(PlayType::ReclaimBall, FormationKind::F442));
  State state = open_state({-50, 0}, {-20, 0}, Possession::Them);
  state.self_goalie = true;
  static_cast<void>(sequencer.run_play(state));
  EXPECT_EQ(sequencer.candidate_names(),
            with_always({"catch_ball", "intercept_scoring_attempt", "defend_goal_line"}));
  // The ball in the box: the goalie comes out for it.
  state.ball.position = {-45, 5};
  state.high_level.fastest_teammate = 7;
  static_cast<void>(sequencer.run_play(state));
  EXPECT_EQ(sequencer.candidate_names(),
            with_always({"catch_ball", "intercept_scoring_attempt", "defend_goal_line",
                         "intercept_close", "intercept"}));
}

TEST(SequencerTest, OurFreeKickTakerGoesToTheBallAndPasses) {
  Sequencer sequencer(default_model());
  sequencer.set_play(make_play(PlayType::FreekickUs, FormationKind::F433, 7));
  State state = open_state({0, 0}, {5, 0}, Possession::Us);
  state.play_mode = rcss::PlayMode::FreeKickL;
  state.high_level.situation = PlaySituation::FreeKickUs;
  static_cast<void>(sequencer.run_play(state));
  EXPECT_EQ(sequencer.candidate_names(), with_always({"go_to_ball"}));
  state.ball.position = {0.5, 0};
  static_cast<void>(sequencer.run_play(state));
  // No dribbling: the taker may not play the ball twice.
  EXPECT_EQ(sequencer.candidate_names(),
            with_always({"kick_to", "direct_pass", "leading_pass", "through_pass", "clear_ball"}));
}

// Issue 15: HELIOS base scored 4 of 14 goals within 60 cycles of our goal
// kicks, each a short pass from the box picked up at its edge. The goal
// kick (and the goalie's free kick) now goes long to the formation's winger
// on the ball's side, over a safe short pass.
TEST(SequencerTest, OurGoalKickGoesLongToTheWingerOnTheBallsSide) {
  Sequencer sequencer(default_model());
  sequencer.set_play(make_play(PlayType::GoalKickUs, FormationKind::F433, 1));
  State state = open_state({-47.5, 9.16}, {-47.0, 9.16}, Possession::Us);
  // We are the goalie, number 1.
  state.self_unum = 1;
  state.teammates[0] = state.teammates[6];
  state.teammates[6] = world::PlayerEstimate{};
  state.self_goalie = true;
  state.play_mode = rcss::PlayMode::GoalKickL;
  state.high_level.situation = PlaySituation::GoalKickUs;
  // A free team-mate 12 m away: a safe short pass.
  put_teammate(state, 2, {-38.0, 17.0});
  // 4-3-3's number 11 at (5, 20) shifted with the ball in our half, a
  // forward dropping back with 0.8 of the ball's x: (5 − 37.6, 0.75·20 + 4.58).
  EXPECT_EQ(sequencer.long_kick_receiver(state), 11);
  EXPECT_TRUE(sequencer.home(state, 11).isApprox(Eigen::Vector2d(-32.6, 19.58)));
  static_cast<void>(sequencer.run_play(state));
  EXPECT_EQ(sequencer.candidate_names(),
            with_always({"hold_ball", "kick_to", "direct_pass", "leading_pass", "through_pass",
                         "clear_ball"}));
  const auto* winner = sequencer.root().last_arbitration().source(controller::Channel::Body);
  ASSERT_NE(winner, nullptr);
  EXPECT_EQ(winner->name(), "kick_to");
  // On the other side, number 9 (4-3-3's (5, −20)).
  state.teammates[0].position.y() = -9.16;
  state.ball.position.y() = -9.16;
  EXPECT_EQ(sequencer.long_kick_receiver(state), 9);
  // A field player's free kick is not a goal kick: kick_to shoots again,
  // and from midfield there is no shot, so the pass wins.
  sequencer.set_play(make_play(PlayType::FreekickUs, FormationKind::F433, 7));
  State free_kick = open_state({-20.5, 0}, {-20, 0}, Possession::Us);
  free_kick.play_mode = rcss::PlayMode::FreeKickL;
  free_kick.high_level.situation = PlaySituation::FreeKickUs;
  put_teammate(free_kick, 6, {-10.0, 5.0});
  static_cast<void>(sequencer.run_play(free_kick));
  const auto* pass = sequencer.root().last_arbitration().source(controller::Channel::Body);
  ASSERT_NE(pass, nullptr);
  EXPECT_NE(pass->name(), "kick_to");
}

TEST(SequencerTest, TheirSetPlayKeepsTheKickOffDistance) {
  Sequencer sequencer(default_model());
  sequencer.set_play(make_play(PlayType::FreekickThem, FormationKind::F442));
  State state = open_state({-20, 0}, {-25, -5}, Possession::Them);
  state.play_mode = rcss::PlayMode::FreeKickR;
  state.high_level.situation = PlaySituation::FreeKickThem;
  static_cast<void>(sequencer.run_play(state));
  // In our half with no receiver known 7 keeps its home (3 is the wall).
  EXPECT_EQ(sequencer.candidate_names(), with_always({"move_to_pos"}));
  // Home (−17 − 12.5, 0.75·−7 − 2.5: the ball is in our half) is 5.3 m
  // from the ball: pushed out to 10.15.
  EXPECT_EQ(sequencer.home(state, 7), Eigen::Vector2d(-29.5, -7.75));
  const auto* move = dynamic_cast<const controller::behaviors::MoveToPos*>(
      sequencer.root().candidates()[kAlways.size()].behavior);
  ASSERT_NE(move, nullptr);
  ASSERT_TRUE(move->home());
  EXPECT_NEAR((*move->home() - state.ball.position).norm(), 9.15 + 1.0, 1e-12);
}

TEST(SequencerTest, TheirSetPlayInOurHalfGetsAWallAndMarkedReceivers) {
  Sequencer sequencer(default_model());
  sequencer.set_play(make_play(PlayType::FreekickThem, FormationKind::F442));
  // Their free kick at (−25, −5): the taker beside the ball, a receiver 6 m
  // from it near 7's home, and one in our box.
  State state = open_state({-20, 0}, {-25, -5}, Possession::Them);
  state.play_mode = rcss::PlayMode::FreeKickR;
  state.high_level.situation = PlaySituation::FreeKickThem;
  put_opponent(state, 9, {-25.5, -5});
  put_opponent(state, 10, {-31, -12});
  put_opponent(state, 11, {-44, 2});
  static_cast<void>(sequencer.run_play(state));
  EXPECT_EQ(sequencer.candidate_names(), with_always({"set_play_guard"}));
  const auto* guard = dynamic_cast<const controller::behaviors::GoTo*>(
      sequencer.root().candidates()[kAlways.size()].behavior);
  ASSERT_NE(guard, nullptr);
  ASSERT_TRUE(guard->target());
  std::array<Eigen::Vector2d, 11> homes;
  for (int unum = 1; unum <= 11; ++unum) {
    homes[static_cast<std::size_t>(unum - 1)] =
        SetPlayDefence::clear_of(state.ball.position, sequencer.home(state, unum));
  }
  const auto duties = SetPlayDefence::assign(state, homes);
  EXPECT_EQ(duties[6].kind, SetPlayDuty::Kind::Mark);
  EXPECT_EQ(duties[6].opponent, 10);
  EXPECT_EQ(*guard->target(), duties[6].spot);
  // In their half the formation and the Coordinator's marking, as before.
  state.ball.position = {10, 0};
  static_cast<void>(sequencer.run_play(state));
  EXPECT_EQ(sequencer.candidate_names(), with_always({"move_to_pos", "mark"}));
}

TEST(SequencerTest, AnAwardedTaskRunsWithTheTaskWeight) {
  Sequencer sequencer(default_model());
  sequencer.set_play(make_play(PlayType::ReclaimBall, FormationKind::F442));
  coordinator::Task task;
  task.id = 4;
  task.kind = coordinator::TaskKind::Mark;
  task.params.unum = 9;
  sequencer.set_task(task);
  State state = open_state({-10, 0}, {20, 0}, Possession::Them);
  put_opponent(state, 9, {-25, 10});
  const auto vote = sequencer.run_play(state);
  const auto& candidates = sequencer.root().candidates();
  ASSERT_GT(candidates.size(), kAlways.size());
  EXPECT_EQ(candidates[kAlways.size()].behavior->name(), "task_mark");
  EXPECT_DOUBLE_EQ(candidates[kAlways.size()].weight, Sequencer::kTaskWeight);
  EXPECT_DOUBLE_EQ(vote.utility, 0.6 * Sequencer::kTaskWeight);
}

TEST(SequencerTest, TriggersTypeChangedDoneAndDeadline) {
  Sequencer sequencer(default_model());
  Play drive = make_play(PlayType::Drive, FormationKind::F433);
  drive.deadline_cycle = 150;
  sequencer.set_play(drive);
  State state = open_state({0, 0}, {10, 0}, Possession::Us);
  EXPECT_FALSE(sequencer.check(state));
  state.high_level.possession = Possession::Them;
  EXPECT_EQ(sequencer.check(state), ReplanReason::PlayTypeChanged);
  state.high_level.possession = Possession::Us;
  state.cycle = 151;
  EXPECT_EQ(sequencer.check(state), ReplanReason::DeadlinePassed);
  state.ball.position = {25, 0};
  EXPECT_EQ(sequencer.check(state), ReplanReason::PlayDone);
  ASSERT_TRUE(sequencer.play());
  EXPECT_TRUE(sequencer.play()->done);
}

TEST(SequencerTest, StuckWhenTheSameMovementGetsNowhere) {
  Sequencer sequencer(default_model());
  sequencer.set_play(make_play(PlayType::Drive, FormationKind::F433));
  State state = open_state({-30, 0}, {10, 0}, Possession::Us);
  for (int i = 0; i < Sequencer::kStuckCycles; ++i) {
    EXPECT_FALSE(sequencer.check(state)) << i;
    static_cast<void>(sequencer.run_play(state));
    ++state.cycle;
    state.ball.seen_cycle = state.cycle;
  }
  EXPECT_EQ(sequencer.check(state), ReplanReason::Stuck);
  // The history starts again after the alert.
  EXPECT_FALSE(sequencer.check(state));
}

TEST(SequencerTest, LoopingWhenTwoMovementsTakeTurns) {
  Sequencer sequencer(default_model());
  sequencer.set_play(make_play(PlayType::Drive, FormationKind::F433));
  State state = open_state({-30, 0}, {10, 0}, Possession::Us);
  for (int i = 0; i < Sequencer::kLoopCycles; ++i) {
    // Every other cycle the ball is lost: search_ball and move_to_pos alternate.
    state.ball.seen_cycle = i % 2 == 0 ? state.cycle : -1;
    static_cast<void>(sequencer.run_play(state));
    state.teammates[6].position.x() += 0.5;
    ++state.cycle;
  }
  EXPECT_EQ(sequencer.check(state), ReplanReason::Looping);
}

}  // namespace
}  // namespace hamr::agent::sequencer
