#include "sim/log/text_log.hpp"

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

TEST(TextLogTest, WritesTheSpecExampleAndRenames) {
  TempDir dir;
  world::World w = make_test_world();
  w.params.text_log_dir = dir.str();
  w.params.text_log_dated = false;
  const world::Player& p = join(w, rcss::Side::Left, 1, {0.0, 0.0});
  auto log = TextLog::open(w.params, std::tm{});
  ASSERT_TRUE(log) << log.error();
  EXPECT_EQ(log->path(), dir.str() + "incomplete.rcl");

  w.stoppage_time = 18;
  log->recv_player(w, p, "(init TeamA (version 19))");
  w.stoppage_time = 23;
  log->recv_trainer(w, "(move (player TeamA 1) -10 0 0 0 0)");
  w.stoppage_time = 28;
  log->recv_trainer(w, "(change_mode play_on)");
  log->referee(w, "play_on");
  w.time = 3;
  w.stoppage_time = 0;
  log->recv_player(w, p, "(say \"hello\")");
  log->recv_online_coach(w, rcss::Side::Right, "(say (freeform \"x\"))");

  const auto final_path = log->close(w, {"", ""});
  ASSERT_TRUE(final_path) << final_path.error();
  EXPECT_EQ(*final_path, dir.str() + "TeamA_0-vs-TeamB_0.rcl");
  EXPECT_EQ(files_in(dir.path()), std::vector<std::string>{"TeamA_0-vs-TeamB_0.rcl"});
  EXPECT_EQ(read_lines(*final_path),
            (std::vector<std::string>{
                "0,18\tRecv TeamA_1: (init TeamA (version 19))",
                "0,23\tRecv Coach: (move (player TeamA 1) -10 0 0 0 0)",
                "0,28\tRecv Coach: (change_mode play_on)",
                "0,28\t(referee play_on)",
                "3,0\tRecv TeamA_1: (say \"hello\")",
                "3,0\tRecv TeamB_Coach: (say (freeform \"x\"))",
            }));
}

}  // namespace
}  // namespace hamr::sim::log
