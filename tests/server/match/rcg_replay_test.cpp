#include "server/match/rcg_replay.hpp"

#include <fstream>

#include <gtest/gtest.h>

#include "sim/log/game_log.hpp"
#include "tests/sim/log/temp_dir.hpp"
#include "tests/sim/sensors/test_world.hpp"

namespace hamr::server::match {
namespace {

using sim::log::testing::TempDir;
using sim::sensors::testing::join;
using sim::sensors::testing::make_test_world;

// Writes a real RCG with our writer: kick-off at 0, play on 1..9 with the
// left 7 walking and the ball rolling, a goal at 5 (a stoppage repeats
// cycle 5 with the ball moved to the centre), time over at 10.
std::string write_log(const TempDir& dir) {
  sim::world::World w = make_test_world();
  w.params.game_log_dir = dir.str();
  w.params.game_log_dated = false;
  join(w, rcss::Side::Left, 7, {-10.0, 5.0}, 90.0);
  join(w, rcss::Side::Right, 1, {50.0, 0.0});
  w.players[11].goalie = true;
  auto log = sim::log::GameLog::open(w.params, std::tm{});
  EXPECT_TRUE(log) << log.error();
  log->write_header(w, "(player_param (player_types 18))");
  w.play_mode = rcss::PlayMode::KickOffL;
  log->record_step(w);
  w.play_mode = rcss::PlayMode::PlayOn;
  for (int cycle = 1; cycle < 10; ++cycle) {
    w.time = cycle;
    w.player(rcss::Side::Left, 7).pos.x() = -10.0 + cycle;
    w.ball.pos = {cycle * 2.0, -1.0};
    w.ball.vel = {0.5, 0.0};
    if (cycle == 5) {
      w.play_mode = rcss::PlayMode::GoalL;
      w.teams[0].score = 1;
      log->record_step(w);
      w.stoppage_time = 1;
      w.ball.pos = {0.0, 0.0};
      log->record_step(w);
      w.stoppage_time = 0;
      w.play_mode = rcss::PlayMode::PlayOn;
      continue;
    }
    log->record_step(w);
    log->write_msg(cycle, 2, "Recv TeamA_7: (dash 100)");
  }
  w.time = 10;
  w.play_mode = rcss::PlayMode::TimeOver;
  log->record_step(w);
  auto path = log->close(w, {"", ""});
  EXPECT_TRUE(path) << path.error();
  return *path;
}

TEST(RcgReplayTest, ReadsTheCyclesAskedForFromOurWritersLog) {
  TempDir dir;
  const std::string path = write_log(dir);

  const auto page = read_replay_frames(path, 3, 6);
  ASSERT_TRUE(page) << page.error();
  ASSERT_EQ(page->frames.size(), 4U);
  EXPECT_EQ(page->frames[0].cycle, 3);
  EXPECT_EQ(page->frames[3].cycle, 6);
  ASSERT_TRUE(page->next);
  EXPECT_EQ(*page->next, 7);

  const Frame& third = page->frames[0];
  EXPECT_EQ(third.play_mode, rcss::PlayMode::PlayOn);
  EXPECT_EQ(third.left_team, "TeamA");
  EXPECT_EQ(third.right_team, "TeamB");
  EXPECT_EQ(third.left_score, 0);
  EXPECT_DOUBLE_EQ(third.ball_x, 6.0);
  EXPECT_DOUBLE_EQ(third.ball_y, -1.0);
  EXPECT_DOUBLE_EQ(third.ball_vx, 0.5);
  ASSERT_EQ(third.players.size(), 2U);
  EXPECT_EQ(third.players[0].side, rcss::Side::Left);
  EXPECT_EQ(third.players[0].unum, 7);
  EXPECT_DOUBLE_EQ(third.players[0].x, -7.0);
  EXPECT_DOUBLE_EQ(third.players[0].y, 5.0);
  EXPECT_DOUBLE_EQ(third.players[0].body, 90.0);
  EXPECT_TRUE(third.players[1].goalie);

  // The goal's stoppage shows cycle 5 twice: the page keeps the last show.
  const Frame& goal = page->frames[2];
  EXPECT_EQ(goal.cycle, 5);
  EXPECT_EQ(goal.play_mode, rcss::PlayMode::GoalL);
  EXPECT_EQ(goal.left_score, 1);
  EXPECT_DOUBLE_EQ(goal.ball_x, 0.0);
  EXPECT_EQ(page->frames[3].left_score, 1);
}

TEST(RcgReplayTest, TheLastPageHasNoNextAndAPageAfterTheEndIsEmpty) {
  TempDir dir;
  const std::string path = write_log(dir);
  const auto all = read_replay_frames(path, 0, 1000);
  ASSERT_TRUE(all) << all.error();
  ASSERT_EQ(all->frames.size(), 11U);
  EXPECT_EQ(all->frames.front().cycle, 0);
  EXPECT_EQ(all->frames.front().play_mode, rcss::PlayMode::KickOffL);
  EXPECT_EQ(all->frames.back().cycle, 10);
  EXPECT_EQ(all->frames.back().play_mode, rcss::PlayMode::TimeOver);
  EXPECT_FALSE(all->next);

  const auto after = read_replay_frames(path, 11, 20);
  ASSERT_TRUE(after) << after.error();
  EXPECT_TRUE(after->frames.empty());
  EXPECT_FALSE(after->next);
}

TEST(RcgReplayTest, AStepKeepsTheFirstFrameOfEachSlotOfCycles) {
  TempDir dir;
  const std::string path = write_log(dir);
  // Slots 1, 4, 7, 10 of cycles 1..10: one frame each; cycle 4's slot is 4..6.
  const auto page = read_replay_frames(path, 1, 10, true, 3);
  ASSERT_TRUE(page) << page.error();
  std::vector<int> cycles;
  for (const auto& frame : page->frames) cycles.push_back(frame.cycle);
  EXPECT_EQ(cycles, (std::vector<int>{1, 4, 7, 10}));
  EXPECT_DOUBLE_EQ(page->frames[1].players[0].x, -6.0);
  EXPECT_FALSE(page->next);

  // The goal's stoppage repeats cycle 5: its slot keeps the last show.
  const auto goal = read_replay_frames(path, 5, 9, true, 5);
  ASSERT_TRUE(goal) << goal.error();
  ASSERT_EQ(goal->frames.size(), 1U);
  EXPECT_EQ(goal->frames[0].cycle, 5);
  EXPECT_DOUBLE_EQ(goal->frames[0].ball_x, 0.0);
  ASSERT_TRUE(goal->next);
  EXPECT_EQ(*goal->next, 10);
}

TEST(RcgReplayTest, AMissingOrCorruptLogIsAClearError) {
  TempDir dir;
  const auto missing = read_replay_frames(dir.path() / "none.rcg", 0, 10);
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().find("cannot open the game log"), std::string::npos);

  std::ofstream(dir.path() / "binary.rcg") << "ULG3\x01\x02";
  const auto binary = read_replay_frames(dir.path() / "binary.rcg", 0, 10);
  ASSERT_FALSE(binary);
  EXPECT_EQ(binary.error(), "not a text RCG game log (ULG4, ULG5 or ULG6)");

  std::ofstream(dir.path() / "cut.rcg") << "ULG5\n(show 0 ((b) 0 0 0 0))\n(show 1 ((b) 0 zero 0 0))\n";
  const auto cut = read_replay_frames(dir.path() / "cut.rcg", 0, 10);
  ASSERT_FALSE(cut);
  EXPECT_EQ(cut.error(), "line 3: bad ball numbers");
}

TEST(RcgReplayTest, ALogStillBeingWrittenIgnoresItsHalfWrittenLastLine) {
  TempDir dir;
  std::ofstream(dir.path() / "incomplete.rcg") << "ULG5\n(show 0 ((b) 0 0 0 0))\n(show 1 ((b) 1";
  const auto growing = read_replay_frames(dir.path() / "incomplete.rcg", 0, 10, false);
  ASSERT_TRUE(growing) << growing.error();
  ASSERT_EQ(growing->frames.size(), 1U);
  EXPECT_EQ(growing->frames[0].cycle, 0);
}

}  // namespace
}  // namespace hamr::server::match
