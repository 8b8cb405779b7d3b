#include "server/experiment/disk_need.hpp"

#include <gtest/gtest.h>

#include <map>

namespace hamr::server::experiment {
namespace {

PlanArm arm(int games, int half_time, int left_players, int right_players) {
  PlanArm a;
  a.games = games;
  a.config.half_time = half_time;
  a.config.left.players = left_players;
  a.config.right.players = right_players;
  return a;
}

// A probe of made-up filesystems: path -> (device, free bytes).
RoomProbe rooms(std::map<std::filesystem::path, FilesystemRoom> known) {
  return [known](const std::filesystem::path& path) -> std::optional<FilesystemRoom> {
    const auto found = known.find(path);
    if (found == known.end()) {
      return std::nullopt;
    }
    return found->second;
  };
}

TEST(DiskNeedTest, ScalesWithGamesCyclesAndPlayers) {
  Plan plan;
  // One arm of thesis-ch5: 30 games of 2 x 3000 cycles, 22 players, so
  // 3 960 000 player-cycles; and 2 short 3-v-3 games of 2 x 50 cycles.
  plan.arms = {arm(30, 300, 11, 11), arm(2, 5, 3, 3)};
  const auto need = estimate_disk_need(plan);
  const std::uintmax_t player_cycles = 30ULL * 6000 * 22 + 2ULL * 100 * 6;
  EXPECT_EQ(need.database_bytes, player_cycles * kDatabaseBytesPerPlayerCycle);
  EXPECT_EQ(need.log_bytes, player_cycles * kLogBytesPerPlayerCycle);
  // The measured full-length game the constants come from: 41 MB of
  // database and 29 MB of logs.
  EXPECT_NEAR(static_cast<double>(6000 * 22 * kDatabaseBytesPerPlayerCycle), 41e6, 0.5e6);
  EXPECT_NEAR(static_cast<double>(6000 * 22 * kLogBytesPerPlayerCycle), 29e6, 0.5e6);
}

TEST(DiskNeedTest, OneFilesystemMustHoldTheDatabaseAndTheLogsTogether) {
  const DiskNeed need{6'000'000'000, 4'000'000'000};
  const auto tight = rooms({{"/data/hamr.db", {1, 9'000'000'000}}, {"/data/matches", {1, 9'000'000'000}}});
  const auto warnings = disk_warnings(need, "/data/hamr.db", "/data/matches", tight);
  ASSERT_EQ(warnings.size(), 1U);
  EXPECT_EQ(warnings[0],
            "the plan writes about 10.0 GB (database 6.0 GB, game logs 4.0 GB) where "
            "/data/matches is, which has 9.0 GB free: it may fill before the plan ends");
  const auto roomy = rooms({{"/data/hamr.db", {1, 11'000'000'000}}, {"/data/matches", {1, 11'000'000'000}}});
  EXPECT_TRUE(disk_warnings(need, "/data/hamr.db", "/data/matches", roomy).empty());
}

TEST(DiskNeedTest, SeparateFilesystemsAreEachWeighedAgainstTheirShare) {
  const DiskNeed need{6'000'000'000, 4'000'000'000};
  const auto split = rooms({{"/db/hamr.db", {1, 5'000'000'000}}, {"/logs", {2, 5'000'000'000}}});
  const auto warnings = disk_warnings(need, "/db/hamr.db", "/logs", split);
  ASSERT_EQ(warnings.size(), 1U);
  EXPECT_NE(warnings[0].find("about 6.0 GB (database) where /db/hamr.db is"), std::string::npos)
      << warnings[0];
  const auto both_short = rooms({{"/db/hamr.db", {1, 1'000'000'000}}, {"/logs", {2, 1'000'000'000}}});
  EXPECT_EQ(disk_warnings(need, "/db/hamr.db", "/logs", both_short).size(), 2U);
}

TEST(DiskNeedTest, AnInMemoryStoreOrAnUnknownFilesystemAddsNoWarning) {
  const DiskNeed need{6'000'000'000, 4'000'000'000};
  const auto small = rooms({{"/logs", {2, 5'000'000'000}}});
  EXPECT_TRUE(disk_warnings(need, "", "/logs", small).empty());
  EXPECT_TRUE(disk_warnings(need, "/nowhere/hamr.db", "/nowhere/logs", small).empty());
}

TEST(DiskNeedTest, TheRealProbeAnswersForAPathNotCreatedYet) {
  const auto here = probe_room(std::filesystem::temp_directory_path());
  ASSERT_TRUE(here.has_value());
  const auto later = probe_room(std::filesystem::temp_directory_path() / "not-yet" / "hamr.db");
  ASSERT_TRUE(later.has_value());
  EXPECT_EQ(later->device, here->device);
  EXPECT_GT(later->available_bytes, 0U);
}

}  // namespace
}  // namespace hamr::server::experiment
