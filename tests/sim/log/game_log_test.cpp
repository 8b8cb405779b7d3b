#include "sim/log/game_log.hpp"

#include <algorithm>
#include <filesystem>

#include <gtest/gtest.h>

#include "tests/sim/log/temp_dir.hpp"
#include "tests/sim/sensors/test_world.hpp"

namespace hamr::sim::log {
namespace {

using sensors::testing::join;
using sensors::testing::make_test_world;
using testing::files_in;
using testing::read_lines;
using testing::TempDir;

std::tm match_start_time() {
  std::tm t{};
  t.tm_year = 2026 - 1900;
  t.tm_mon = 0;
  t.tm_mday = 2;
  t.tm_hour = 3;
  t.tm_min = 4;
  t.tm_sec = 5;
  return t;
}

std::size_t count_prefix(const std::vector<std::string>& lines, const std::string& prefix) {
  return static_cast<std::size_t>(std::count_if(lines.begin(), lines.end(), [&](const std::string& l) {
    return l.rfind(prefix, 0) == 0;
  }));
}

// Plays a tiny match through the writer: two before_kick_off cycles, the
// kick-off, play, a goal, two time_over steps.
void play(GameLog& log, world::World& w) {
  log.write_header(w, "(player_param (player_types 18))");
  log.record_step(w);  // before_kick_off: nothing
  log.record_step(w);
  w.play_mode = rcss::PlayMode::KickOffL;
  log.record_step(w);
  w.time = 1;
  w.play_mode = rcss::PlayMode::PlayOn;
  log.record_step(w);
  log.write_msg(1, 2, "two\nlines");
  w.time = 2;
  w.play_mode = rcss::PlayMode::GoalL;
  w.teams[0].score = 1;
  log.record_step(w);
  w.stoppage_time = 1;  // stoppage: same TIME again
  log.record_step(w);
  w.time = 3;
  w.stoppage_time = 0;
  w.play_mode = rcss::PlayMode::TimeOver;
  log.record_step(w);
  log.record_step(w);
}

TEST(GameLogTest, WritesTheUlg6RecordAndRenamesAtTheEnd) {
  TempDir dir;
  world::World w = make_test_world();
  w.params.game_log_dir = dir.str() + "games";
  join(w, rcss::Side::Left, 1, {-10.0, 0.0});
  auto log = GameLog::open(w.params, match_start_time());
  ASSERT_TRUE(log) << log.error();
  EXPECT_EQ(log->path(), dir.str() + "games/incomplete.rcg");
  play(*log, w);
  log->flush();
  EXPECT_EQ(count_prefix(read_lines(log->path()), "(show "), 5U);

  const auto final_path = log->close(w, {"", ""});
  ASSERT_TRUE(final_path) << final_path.error();
  EXPECT_EQ(*final_path, dir.str() + "games/20260102030405-TeamA_1-vs-TeamB_0.rcg");
  EXPECT_EQ(files_in(dir.path() / "games"),
            std::vector<std::string>{"20260102030405-TeamA_1-vs-TeamB_0.rcg"});

  const std::vector<std::string> lines = read_lines(*final_path);
  ASSERT_GE(lines.size(), 4U);
  EXPECT_EQ(lines[0], "ULG6");
  EXPECT_EQ(lines[1].rfind("(server_param (", 0), 0U);
  EXPECT_EQ(lines[2], "(player_param (player_types 18))");
  EXPECT_EQ(lines[3].rfind("(player_type (id 0)", 0), 0U);
  const std::size_t body = 3 + w.player_types.size();
  const std::vector<std::string> rest(lines.begin() + static_cast<std::ptrdiff_t>(body), lines.end());
  ASSERT_EQ(rest.size(), 14U);
  EXPECT_EQ(rest[0], "(playmode 0 kick_off_l)");
  EXPECT_EQ(rest[1], "(team 0 TeamA TeamB 0 0)");
  EXPECT_EQ(rest[2].rfind("(show 0 ((b) 0 0 0 0) ((l 1) 0 0x1 -10 0 0 0 0 0 (v h 120) (fp 0 0) "
                          "(s 8000 1 1 130600) (c 0 0 0 0 0 0 0 0 0 0 0 0)) ((l 2) 0 0 -6 -37",
                          0),
            0U)
      << rest[2];
  EXPECT_EQ(rest[3], "(playmode 1 play_on)");
  EXPECT_EQ(rest[4].rfind("(show 1 ", 0), 0U);
  EXPECT_EQ(rest[5], "(msg 1 2 \"two lines\")");
  EXPECT_EQ(rest[6], "(playmode 2 goal_l)");
  EXPECT_EQ(rest[7], "(team 2 TeamA TeamB 1 0)");
  EXPECT_EQ(rest[8].rfind("(show 2 ", 0), 0U);
  EXPECT_EQ(rest[9].rfind("(show 2 ", 0), 0U);
  EXPECT_EQ(rest[10], "(playmode 3 time_over)");
  EXPECT_EQ(rest[11].rfind("(show 3 ", 0), 0U);
  EXPECT_EQ(rest[12], "(msg 3 1 \"(result 202601020304 TeamA_1-vs-TeamB_0)\")");
  EXPECT_EQ(rest[13], "(team 3 TeamA TeamB 1 0)");
}

TEST(GameLogTest, OlderVersionsUseTheOlderShowFormat) {
  TempDir dir;
  world::World w = make_test_world();
  w.params.game_log_dir = dir.str();
  w.params.game_log_version = 4;
  w.params.game_log_dated = false;
  join(w, rcss::Side::Left, 1, {-10.0, 0.0});
  auto log = GameLog::open(w.params, match_start_time());
  ASSERT_TRUE(log) << log.error();
  play(*log, w);
  const auto final_path = log->close(w, {"", ""});
  ASSERT_TRUE(final_path) << final_path.error();
  EXPECT_EQ(*final_path, dir.str() + "TeamA_1-vs-TeamB_0.rcg");
  const std::vector<std::string> lines = read_lines(*final_path);
  EXPECT_EQ(lines[0], "ULG4");
  const auto show = std::find_if(lines.begin(), lines.end(),
                                 [](const std::string& l) { return l.rfind("(show ", 0) == 0; });
  ASSERT_NE(show, lines.end());
  EXPECT_NE(show->find("((l 1) 0 0x1 -10 0 0 0 0 0 (v h 120) (s 8000 1 1) (c 0 0 0 0 0 0 0 0 0 0 0))"),
            std::string::npos)
      << *show;
}

TEST(GameLogTest, FixedNameIsNeverRenamed) {
  TempDir dir;
  world::World w = make_test_world();
  w.params.game_log_dir = dir.str();
  w.params.game_log_fixed = true;
  w.params.game_log_fixed_name = "match";
  auto log = GameLog::open(w.params, match_start_time());
  ASSERT_TRUE(log) << log.error();
  EXPECT_EQ(log->path(), dir.str() + "match.rcg");
  const auto final_path = log->close(w, {"", ""});
  ASSERT_TRUE(final_path);
  EXPECT_EQ(*final_path, dir.str() + "match.rcg");
  EXPECT_EQ(read_lines(*final_path).size(), 2U);  // result msg and team line
}

TEST(GameLogTest, RejectsBinaryVersionsAndUnwritableDirectories) {
  world::World w = make_test_world();
  w.params.game_log_version = 3;
  EXPECT_FALSE(GameLog::open(w.params, match_start_time()));
  TempDir dir;
  const std::string blocker = dir.str() + "file";
  std::ofstream(blocker) << "x";
  w.params.game_log_version = 6;
  w.params.game_log_dir = blocker + "/sub";
  const auto log = GameLog::open(w.params, match_start_time());
  ASSERT_FALSE(log);
  EXPECT_NE(log.error().find("sub"), std::string::npos) << log.error();
}

TEST(GameLogTest, RecordsMessagesOnlyWhenAskedAndNotAfterTimeOver) {
  TempDir dir;
  world::World w = make_test_world();
  w.params.game_log_dir = dir.str();
  w.params.game_log_fixed = true;
  w.time = 8;
  {
    auto log = GameLog::open(w.params, match_start_time());
    ASSERT_TRUE(log);
    log->record_message(w, "Recv TeamA_1: (dash 100)");
    log->flush();
    EXPECT_TRUE(read_lines(log->path()).empty());
  }
  w.params.record_messages = true;
  auto log = GameLog::open(w.params, match_start_time());
  ASSERT_TRUE(log);
  log->record_message(w, "Recv TeamA_1: (dash 100)");
  w.play_mode = rcss::PlayMode::TimeOver;
  log->record_message(w, "Recv TeamA_1: (dash 50)");
  log->flush();
  EXPECT_EQ(read_lines(log->path()),
            std::vector<std::string>{"(msg 8 2 \"Recv TeamA_1: (dash 100)\")"});
}

TEST(GameLogTest, BuffersUntilFlushed) {
  TempDir dir;
  world::World w = make_test_world();
  w.params.game_log_dir = dir.str();
  auto log = GameLog::open(w.params, match_start_time());
  ASSERT_TRUE(log);
  log->write_header(w, "(player_param)");
  w.play_mode = rcss::PlayMode::PlayOn;
  const std::size_t header_size = std::filesystem::file_size(log->path());
  log->record_step(w);
  EXPECT_EQ(std::filesystem::file_size(log->path()), header_size);
  log->flush();
  EXPECT_GT(std::filesystem::file_size(log->path()), header_size);
}

}  // namespace
}  // namespace hamr::sim::log
