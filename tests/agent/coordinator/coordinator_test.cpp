#include "agent/coordinator/coordinator.hpp"

#include <gtest/gtest.h>

#include <string>

namespace hamr::agent::coordinator {
namespace {

namespace sensors = rcss::sensors;

sensors::Hear teammate_says(int unum, std::string text, int cycle) {
  sensors::Hear hear;
  hear.time = cycle;
  hear.source = sensors::HearSource::Teammate;
  hear.unum = unum;
  hear.direction = 10.0;
  hear.message = std::move(text);
  return hear;
}

// Robot `self` at `position` with full stamina; nothing else known.
world::WorldState world_at(int self, int cycle, Eigen::Vector2d position) {
  world::WorldState world;
  world.cycle = cycle;
  world.self_unum = self;
  auto& me = world.teammates[static_cast<std::size_t>(self - 1)];
  me.position = position;
  me.stamina = world.stamina_max;
  me.seen_cycle = cycle;
  return world;
}

Task mark_task(int id, int opponent) {
  Task task;
  task.id = id;
  task.kind = TaskKind::Mark;
  task.params.unum = opponent;
  return task;
}

TEST(CoordinatorTest, TaskUtilityIsFitnessMinusDistanceAndStaminaUsed) {
  Coordinator coordinator(4);
  auto world = world_at(4, 10, {-20.0, 0.0});
  world.teammates[3].stamina = 7000.0;  // 1000 used → 10 m
  world.opponents[8].position = {-20.0, 30.0};
  world.opponents[8].seen_cycle = 10;
  // 100 − (30 + 10)
  EXPECT_DOUBLE_EQ(coordinator.task_utility_for(mark_task(1, 9), world), 60.0);
  // Unknown opponent: 60 m assumed → 100 − 70.
  EXPECT_DOUBLE_EQ(coordinator.task_utility_for(mark_task(1, 5), world), 30.0);
  Coordinator goalie(1, true);
  EXPECT_DOUBLE_EQ(goalie.task_utility_for(mark_task(1, 9), world_at(1, 10, {-50.0, 0.0})), 0.0);
}

TEST(CoordinatorTest, BidsForAnInjectedTaskAndSaysTheBidFirst) {
  Coordinator coordinator(4);
  ASSERT_TRUE(coordinator.inject(mark_task(3, 9), 100));
  auto world = world_at(4, 100, {-20.0, 0.0});
  world.opponents[8].position = {-20.0, 25.0};
  world.opponents[8].seen_cycle = 100;
  world.ball.position = {0.0, 0.0};
  world.ball.seen_cycle = 100;
  // Cycle 100: queued → bidding; our bid is computed and said.
  coordinator.gen_utility(world);
  const auto pick = coordinator.gen_msg(world);
  ASSERT_TRUE(pick.said);
  // 100 − 25 = 75: robot 4, task 3, at cycle 100 ("a").
  EXPECT_EQ(pick.said->text, "a4Bid375");
  EXPECT_EQ(pick.said->kind, "bid");
  EXPECT_EQ(pick.said->layer, Layer::Coordinator);
  // The marking utility (opponent 9 is in our half) and the ball status
  // lost to it.
  ASSERT_EQ(pick.blocked.size(), 2U);
  EXPECT_EQ(pick.blocked[0].kind, "utility");
  EXPECT_EQ(pick.blocked[0].text, "a4Ut900");
  EXPECT_EQ(pick.blocked[1].kind, "ball_status");

  const auto report = coordinator.take_report();
  ASSERT_EQ(report.bids.size(), 1U);
  EXPECT_TRUE(report.bids[0].own);
  EXPECT_EQ(report.bids[0].utility, 75);
  ASSERT_EQ(report.task_events.size(), 2U);
  EXPECT_EQ(report.task_events[0].to, TaskState::Queued);
  EXPECT_EQ(report.task_events[1].to, TaskState::Bidding);
}

TEST(CoordinatorTest, ABeatenBidderFallsQuietAndTheBestBidWins) {
  CoordinatorParams params;
  params.auction.bidding_cycles = 3;
  Coordinator coordinator(4, false, params);
  ASSERT_TRUE(coordinator.inject(mark_task(3, 9), 100));
  auto world = world_at(4, 100, {-20.0, 0.0});
  world.ball.seen_cycle = 100;
  coordinator.gen_utility(world);
  (void)coordinator.gen_msg(world);  // says its bid (40: 60 m unknown)
  // Team-mate 6 bids more.
  coordinator.hear(teammate_says(6, "a6Bid380", 100), 100);
  for (int cycle = 101; cycle <= 102; ++cycle) {
    world = world_at(4, cycle, {-20.0, 0.0});
    world.ball.seen_cycle = cycle;
    coordinator.gen_utility(world);
    const auto pick = coordinator.gen_msg(world);
    // Beaten: no bid again, and no world updates while the round is open.
    EXPECT_FALSE(pick.said) << cycle << ": " << pick.said->text;
  }
  // The round closes at 103: awarded to 6, and we talk again.
  world = world_at(4, 103, {-20.0, 0.0});
  world.ball.seen_cycle = 103;
  coordinator.gen_utility(world);
  const auto after = coordinator.gen_msg(world);
  ASSERT_TRUE(after.said);
  EXPECT_EQ(after.said->kind, "ball_status");
  EXPECT_EQ(coordinator.auction().state(3), TaskState::Awarded);
  EXPECT_EQ(coordinator.auction().assignees(3), std::vector<int>{6});
  EXPECT_FALSE(coordinator.current_task());
  EXPECT_EQ(coordinator.teammate(6).tasks, std::vector<int>{3});
}

TEST(CoordinatorTest, ALateBetterBidRevisesAWrongSelfAward) {
  CoordinatorParams params;
  params.auction.bidding_cycles = 1;
  Coordinator coordinator(4, false, params);
  ASSERT_TRUE(coordinator.inject(mark_task(3, 9), 0));
  auto world = world_at(4, 0, {-20.0, 0.0});
  coordinator.gen_utility(world);
  world.cycle = 1;
  coordinator.gen_utility(world);  // nobody else heard: we win with 40
  ASSERT_TRUE(coordinator.current_task());
  (void)coordinator.take_report();
  // Team-mate 6 had bid 80; we hear it only now.
  coordinator.hear(teammate_says(6, "c6Bid380", 2), 2);
  EXPECT_FALSE(coordinator.current_task());
  EXPECT_EQ(coordinator.auction().assignees(3), std::vector<int>{6});
  world.cycle = 2;
  coordinator.gen_utility(world);
  const auto report = coordinator.take_report();
  ASSERT_FALSE(report.task_events.empty());
  EXPECT_EQ(report.task_events[0].reason, "revised");
  EXPECT_TRUE(report.task_events[0].reassigned);
}

TEST(CoordinatorTest, HoldsAMarkTaskUntilDoneThenReportsIt) {
  CoordinatorParams params;
  params.auction.bidding_cycles = 1;
  params.hold_cycles = 2;
  params.report_repeats = 2;
  Coordinator coordinator(4, false, params);
  ASSERT_TRUE(coordinator.inject(mark_task(3, 9), 10));
  auto world = world_at(4, 10, {-20.0, 0.0});
  world.opponents[8].position = {-20.0, 2.0};
  world.opponents[8].seen_cycle = 10;
  std::vector<std::string> said;
  for (int cycle = 10; cycle <= 16; ++cycle) {
    world.cycle = cycle;
    world.teammates[3].seen_cycle = cycle;
    world.opponents[8].seen_cycle = cycle;
    coordinator.gen_utility(world);
    if (cycle == 11) {
      ASSERT_TRUE(coordinator.current_task());
      EXPECT_EQ(coordinator.current_task()->id, 3);
    }
    const auto pick = coordinator.gen_msg(world);
    if (pick.said) {
      said.push_back(pick.said->text);
    }
  }
  // Bid (98 = 100 − 2) at 10, award at 11, near at 11 and 12 → done at 12,
  // the report said twice (13 is 'd'), then the world updates resume.
  ASSERT_GE(said.size(), 4U);
  EXPECT_EQ(said[0], "a4Bid398");
  EXPECT_EQ(said[2], "c4Done3");
  EXPECT_EQ(said[3], "d4Done3");
  EXPECT_EQ(coordinator.auction().state(3), TaskState::Completed);
  EXPECT_FALSE(coordinator.current_task());
}

TEST(CoordinatorTest, AlertsTheDeliberatorWhenTheAssigneeFallsSilent) {
  CoordinatorParams params;
  params.auction.bidding_cycles = 1;
  params.auction.silence_cycles = 5;
  Coordinator coordinator(4, false, params);
  ASSERT_TRUE(coordinator.inject(mark_task(3, 9), 0));
  auto world = world_at(4, 0, {-20.0, 0.0});
  coordinator.gen_utility(world);
  coordinator.hear(teammate_says(6, "a6Bid399", 0), 0);
  for (int cycle = 1; cycle <= 7; ++cycle) {
    world.cycle = cycle;
    coordinator.gen_utility(world);
    (void)coordinator.gen_msg(world);
  }
  const auto report = coordinator.take_report();
  ASSERT_FALSE(report.alerts.empty());
  EXPECT_EQ(report.alerts[0].reason, "assignee 6 silent");
  EXPECT_EQ(report.alerts[0].task, 3);
}

TEST(CoordinatorTest, HeardWorldUpdatesAreHandedBackAndGarbageIsReported) {
  Coordinator coordinator(4);
  const auto ball = coordinator.hear(teammate_says(7, "eB49494949", 1535), 1535);
  ASSERT_TRUE(ball);
  const auto& status = std::get<BallStatusMessage>(*ball);
  EXPECT_EQ(status.cycle, 1534);
  EXPECT_EQ(status.position, Eigen::Vector2d(0.0, 0.0));
  const auto attacker = coordinator.hear(teammate_says(7, "eBj403-33", 1535), 1535);
  ASSERT_TRUE(attacker);
  EXPECT_EQ(std::get<OpponentAttackerMessage>(*attacker).opponent, 9);

  EXPECT_FALSE(coordinator.hear(teammate_says(8, "hello!!", 1535), 1535));
  sensors::Hear referee;
  referee.source = sensors::HearSource::Referee;
  referee.message = "kick_off_l";
  EXPECT_FALSE(coordinator.hear(referee, 1535));

  const auto report = coordinator.take_report();
  ASSERT_EQ(report.heard.size(), 3U);
  EXPECT_EQ(report.heard[0].kind, "ball_status");
  EXPECT_EQ(report.heard[2].kind, "illegal_character");
  EXPECT_FALSE(report.heard[2].decoded);
  // Even an unreadable message proves team-mate 8 alive.
  EXPECT_EQ(coordinator.teammate(8).last_heard, 1535);
}

TEST(CoordinatorTest, MarkingSkipsWhatTeammatesCoverAndAnnouncesTheChoice) {
  CoordinatorParams params;
  params.utility_period = 100;
  Coordinator coordinator(4, false, params);
  auto world = world_at(4, 20, {-30.0, 0.0});
  world.teammates[3].type = 5;  // fitness 50
  for (int unum : {9, 10}) {
    auto& opponent = world.opponents[static_cast<std::size_t>(unum - 1)];
    opponent.position = {-35.0, unum == 9 ? 5.0 : -10.0};
    opponent.seen_cycle = 20;
  }
  // Team-mate 2 already marks opponent 9 (the nearer one).
  coordinator.hear(teammate_says(2, "a2Mark9", 20), 20);
  coordinator.gen_utility(world);
  ASSERT_TRUE(coordinator.mark_choice());
  EXPECT_EQ(coordinator.mark_choice()->opponent, 10);
  EXPECT_FALSE(coordinator.mark_choice()->double_team);
  // 50 − |(−30,0) − (−35,−10)| = 50 − 11.18 → 38.
  auto pick = coordinator.gen_msg(world);
  ASSERT_TRUE(pick.said);
  EXPECT_EQ(pick.said->text, "a4Ut1038");
  // Held for three cycles, the choice becomes a coverage message.
  for (int cycle = 21; cycle <= 23; ++cycle) {
    world.cycle = cycle;
    coordinator.gen_utility(world);
    pick = coordinator.gen_msg(world);
  }
  ASSERT_TRUE(pick.said);
  EXPECT_EQ(pick.said->text, "d4Mark10");
}

TEST(CoordinatorTest, OnlyEnabledLayersTalk) {
  Coordinator coordinator(4);
  auto world = world_at(4, 5, {0.0, 0.0});
  coordinator.outbound().push({Layer::Deliberator, 99, "play", "f4Play1"});
  auto pick = coordinator.gen_msg(world);
  EXPECT_FALSE(pick.said);
  EXPECT_EQ(pick.muted, 1);
  coordinator.outbound().set_enabled(Layer::Deliberator, true);
  coordinator.outbound().push({Layer::Deliberator, 99, "play", "f4Play1"});
  pick = coordinator.gen_msg(world);
  ASSERT_TRUE(pick.said);
  EXPECT_EQ(pick.said->layer, Layer::Deliberator);
}

}  // namespace
}  // namespace hamr::agent::coordinator
