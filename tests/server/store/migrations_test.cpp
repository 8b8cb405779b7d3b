#include "server/store/migrations.hpp"

#include <unistd.h>

#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <SQLiteCpp/Database.h>

#include "server/store/database.hpp"
#include "server/store/queries.hpp"
#include "server/store/telemetry_writer.hpp"

namespace hamr::server::store {
namespace {

TEST(MigrationsTest, VersionsAreNumberedWithoutGaps) {
  int expected = 1;
  for (const auto& migration : embedded_migrations()) {
    EXPECT_EQ(migration.version, expected) << migration.name;
    EXPECT_FALSE(migration.sql.empty());
    ++expected;
  }
  EXPECT_EQ(latest_schema_version(), expected - 1);
  EXPECT_EQ(embedded_migrations().front().name, "0001_initial.sql");
}

// A database written by a manager of schema 0001 (before the task
// lifecycle) opens in place: ended tasks get their end reason from their
// events, and tasks its finished matches left open end as the match did.
TEST(MigrationsTest, ADatabaseOfSchemaOneUpgradesInPlace) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("hamr-migration-" + std::to_string(::getpid()) + ".db");
  std::filesystem::remove(path);
  {
    SQLite::Database old(path.string(), SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE);
    old.exec(std::string(embedded_migrations().front().sql));
    old.exec("PRAGMA user_version = 1");
    old.exec(
        "INSERT INTO matches (id, created_at, config, seed, left_name, left_architecture, "
        "right_name, right_architecture, status, cycle) VALUES "
        "(1, 't', '{}', 1, 'A', 'hamr', 'B', 'hamr', 'finished', 6000), "
        "(2, 't', '{}', 1, 'A', 'hamr', 'B', 'hamr', 'running', 80)");
    old.exec(
        "INSERT INTO tasks (match_id, id, side, kind, status, status_cycle, assignees, "
        "created_cycle) VALUES (1, 1, 'left', 'goto', 'completed', 90, '[]', 10), "
        "(1, 2, 'left', 'mark', 'underway', 400, '[3]', 20), "
        "(2, 1, 'left', 'mark', 'bidding', 70, '[]', 60)");
    old.exec(
        "INSERT INTO task_events (match_id, task, side, unum, cycle, from_state, to_state, "
        "reason) VALUES (1, 1, 'left', 2, 90, 'underway', 'completed', 'completed by 2')");
  }
  {
    auto db = Database::open(path.string(), Database::Mode::Write);
    ASSERT_TRUE(db) << db.error().message;
    auto& sql = db->sqlite();
    EXPECT_EQ(sql.execAndGet("PRAGMA user_version").getInt(), latest_schema_version());
    EXPECT_EQ(sql.execAndGet("SELECT end_reason FROM tasks WHERE match_id = 1 AND id = 1")
                  .getString(),
              "completed by 2");
    SQLite::Statement expired(sql,
                              "SELECT status, end_reason, ended_cycle, assignees FROM tasks "
                              "WHERE match_id = 1 AND id = 2");
    ASSERT_TRUE(expired.executeStep());
    EXPECT_EQ(expired.getColumn(0).getString(), "expired");
    EXPECT_EQ(expired.getColumn(1).getString(), "match finished");
    EXPECT_EQ(expired.getColumn(2).getInt(), 6000);
    EXPECT_EQ(expired.getColumn(3).getString(), "[]");
    EXPECT_EQ(sql.execAndGet("SELECT reason FROM task_events WHERE match_id = 1 AND task = 2 "
                             "AND unum IS NULL AND to_state = 'expired'")
                  .getString(),
              "match finished");
    EXPECT_EQ(sql.execAndGet("SELECT applied FROM task_events WHERE match_id = 1 AND task = 1")
                  .getInt(),
              1);
    // A match still running (the start-up repair aborts it next) keeps its task open.
    EXPECT_EQ(sql.execAndGet("SELECT status FROM tasks WHERE match_id = 2").getString(), "bidding");
    EXPECT_TRUE(sql.execAndGet("SELECT end_reason FROM tasks WHERE match_id = 2").isNull());
  }
  std::filesystem::remove(path);
  std::filesystem::remove(path.string() + "-wal");
  std::filesystem::remove(path.string() + "-shm");
}

// A database of schema 0002 (the manager before experiments) opens in place:
// its matches are kept, the experiment tables appear empty and take an
// experiment whose game links one of the old matches.
TEST(MigrationsTest, ADatabaseOfSchemaTwoUpgradesInPlace) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("hamr-migration-2-" + std::to_string(::getpid()) + ".db");
  std::filesystem::remove(path);
  {
    SQLite::Database old(path.string(), SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE);
    for (const auto& migration : embedded_migrations()) {
      if (migration.version <= 2) {
        old.exec(std::string(migration.sql));
      }
    }
    old.exec("PRAGMA user_version = 2");
    old.exec(
        "INSERT INTO matches (id, created_at, config, seed, left_name, left_architecture, "
        "right_name, right_architecture, status, cycle, left_score, right_score) VALUES "
        "(1, 't', '{}', 1, 'A', 'hamr', 'B', 'hamr', 'finished', 6000, 2, 1)");
  }
  {
    auto db = Database::open(path.string(), Database::Mode::Write);
    ASSERT_TRUE(db) << db.error().message;
    auto& sql = db->sqlite();
    EXPECT_EQ(sql.execAndGet("PRAGMA user_version").getInt(), latest_schema_version());
    EXPECT_EQ(sql.execAndGet("SELECT left_score FROM matches WHERE id = 1").getInt(), 2);
    EXPECT_EQ(sql.execAndGet("SELECT COUNT(*) FROM experiments").getInt(), 0);
    sql.exec(
        "INSERT INTO experiments (id, name, created_at, plan, studied, seed, side_policy, "
        "parallel) VALUES (1, 'aa', 't', '{}', 'A', 7, 'alternate', 2)");
    sql.exec(
        "INSERT INTO experiment_arms (experiment_id, arm, name, config, games) "
        "VALUES (1, 0, 'hamr-vs-hamr', '{}', 2)");
    sql.exec(
        "INSERT INTO experiment_games (experiment_id, arm, game, seed, studied_side, state, "
        "match_id, attempts, studied_score, opponent_score, goal_diff, cycles) VALUES "
        "(1, 0, 0, 11, 'left', 'finished', 1, 1, 2, 1, 1, 6000), "
        "(1, 0, 1, 12, 'right', 'pending', NULL, 0, NULL, NULL, NULL, NULL)");
    EXPECT_EQ(sql.execAndGet("SELECT m.right_score FROM experiment_games g JOIN matches m "
                             "ON m.id = g.match_id WHERE g.game = 0")
                  .getInt(),
              1);
    // The lifecycle's values are checked: a game of an unknown state is refused.
    EXPECT_ANY_THROW(sql.exec(
        "INSERT INTO experiment_games (experiment_id, arm, game, seed, studied_side, state) "
        "VALUES (1, 0, 2, 13, 'left', 'lost')"));
    // Removing the experiment removes its arms and games, not the matches.
    sql.exec("DELETE FROM experiments WHERE id = 1");
    EXPECT_EQ(sql.execAndGet("SELECT COUNT(*) FROM experiment_games").getInt(), 0);
    EXPECT_EQ(sql.execAndGet("SELECT COUNT(*) FROM matches").getInt(), 1);
  }
  std::filesystem::remove(path);
  std::filesystem::remove(path.string() + "-wal");
  std::filesystem::remove(path.string() + "-shm");
}

// A database of schema 0004 opens in place: its cycle_stats rows are all
// kept, as they were, their index is (match_id) alone, and deleting a match
// still takes its rows with it.
TEST(MigrationsTest, ADatabaseOfSchemaFourKeepsItsCycleStatsUnderTheMatchIndex) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("hamr-migration-4-" + std::to_string(::getpid()) + ".db");
  std::filesystem::remove(path);
  const char* rows_in_order =
      "SELECT group_concat(match_id || ' ' || side || ' ' || unum || ' ' || cycle || ' ' || "
      "decision_us, ';') FROM (SELECT * FROM cycle_stats ORDER BY rowid)";
  std::string before;
  {
    SQLite::Database old(path.string(), SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE);
    for (const auto& migration : embedded_migrations()) {
      if (migration.version <= 4) {
        old.exec(std::string(migration.sql));
      }
    }
    old.exec("PRAGMA user_version = 4");
    old.exec(
        "INSERT INTO matches (id, created_at, config, seed, left_name, left_architecture, "
        "right_name, right_architecture, status, cycle) VALUES "
        "(1, 't', '{}', 1, 'A', 'hamr', 'B', 'hamr', 'finished', 6000), "
        "(2, 't', '{}', 1, 'A', 'hamr', 'B', 'hamr', 'finished', 6000)");
    // A robot may report a cycle twice (before kick-off): both rows stay.
    old.exec(
        "INSERT INTO cycle_stats (match_id, side, unum, cycle, decision_us) VALUES "
        "(1, 'left', 1, 0, 40), (2, 'right', 3, 0, 7), (1, 'left', 1, 0, 41), "
        "(1, 'right', 11, 5, 300), (2, 'left', 2, 1, 12)");
    before = old.execAndGet(rows_in_order).getString();
  }
  {
    auto db = Database::open(path.string(), Database::Mode::Write);
    ASSERT_TRUE(db) << db.error().message;
    auto& sql = db->sqlite();
    EXPECT_EQ(sql.execAndGet("PRAGMA user_version").getInt(), latest_schema_version());
    EXPECT_EQ(sql.execAndGet(rows_in_order).getString(), before);
    EXPECT_EQ(sql.execAndGet("SELECT group_concat(name) FROM sqlite_master WHERE type = 'index' "
                             "AND tbl_name = 'cycle_stats'")
                  .getString(),
              "cycle_stats_by_match");
    SQLite::Statement plan(sql, "EXPLAIN QUERY PLAN SELECT * FROM cycle_stats WHERE match_id = 2");
    ASSERT_TRUE(plan.executeStep());
    EXPECT_EQ(plan.getColumn(3).getString(),
              "SEARCH cycle_stats USING INDEX cycle_stats_by_match (match_id=?)");
    sql.exec("DELETE FROM matches WHERE id = 1");
    EXPECT_EQ(sql.execAndGet(rows_in_order).getString(), "2 right 3 0 7;2 left 2 1 12");
  }
  std::filesystem::remove(path);
  std::filesystem::remove(path.string() + "-wal");
  std::filesystem::remove(path.string() + "-shm");
}

// What the API answers of a match is the same on its 0004 file, read as it
// is, and after 0005 upgraded the file in place: history of every kind,
// message counts, summary and robots.
TEST(MigrationsTest, MigrationFiveChangesNoAnswerOfTheApi) {
  using nlohmann::json;
  const auto path = std::filesystem::temp_directory_path() /
                    ("hamr-migration-5-" + std::to_string(::getpid()) + ".db");
  auto remove = [&] {
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path.string() + suffix);
  };
  remove();
  std::int64_t match = 0;
  {
    auto writer = TelemetryWriter::open(path.string());
    ASSERT_TRUE(writer) << writer.error().message;
    auto created = (*writer)->call([](Recorder& recorder) -> Result<std::int64_t> {
      NewMatch row;
      row.config = json::object();
      row.left_name = "HAMR";
      row.left_architecture = "hamr";
      row.right_name = "HAMR-B";
      row.right_architecture = "hamr";
      auto id = recorder.create_match(row);
      for (int unum = 1; unum <= 3 && id; ++unum) {
        for (const char* side : {"left", "right"}) {
          EXPECT_TRUE(recorder.add_robot(*id, {RobotId{side, unum}, "HAMR", unum == 1}));
          EXPECT_TRUE(recorder.robot_started(*id, RobotId{side, unum}, 100 + unum, 0));
        }
      }
      return id;
    }).get();
    ASSERT_TRUE(created) << created.error().message;
    match = *created;
    for (int cycle = 0; cycle < 40; ++cycle) {
      for (const char* side : {"left", "right"}) {
        for (int unum = 1; unum <= 3; ++unum) {
          const auto robot = std::string(side) + "-" + std::to_string(unum);
          auto line = [&](json event) {
            event["cycle"] = cycle;
            event["robot"] = unum;
            event["team"] = "HAMR";
            (*writer)->submit(match, robot, event.dump());
          };
          const std::string text = "t" + std::to_string(cycle % 5) + std::to_string(unum);
          line({{"event", "say"}, {"kind", "bid"}, {"layer", "coordinator"}, {"text", text}});
          line({{"event", "heard"}, {"kind", "bid"}, {"from", unum % 3 + 1}, {"text", text}});
          if (cycle % 3 == 0) {
            line({{"event", "blocked"}, {"kind", "ball_status"}, {"layer", "sequencer"},
                  {"text", "b"}});
          }
          line({{"event", "utility"}, {"what", "mark"}, {"target", unum + 1},
                {"utility", cycle * 0.5}, {"wire", cycle}});
          line({{"event", "cycle_stats"}, {"decision_us", 100 + cycle}, {"dropped", 0},
                {"task", nullptr}});
          if (cycle % 10 == 0) line({{"event", "replan"}, {"reason", "no_play"}});
        }
      }
    }
    ASSERT_TRUE((*writer)->flush());
  }
  auto answers = [&] {
    auto queries = Queries::open(path.string());
    EXPECT_TRUE(queries) << queries.error().message;
    json all;
    for (const auto kind : {HistoryKind::Events, HistoryKind::Utilities, HistoryKind::Bids,
                            HistoryKind::Awards, HistoryKind::Messages}) {
      all["history"].push_back(*(*queries)->history(match, kind, {}, Page{.limit = 1000}));
    }
    all["robot"] = *(*queries)->history(match, HistoryKind::Messages,
                                        {.robot = "right-2", .from = 5, .to = 30},
                                        Page{.limit = 1000});
    all["counts"] = *(*queries)->message_counts(match, 10, 30);
    all["summary"] = *(*queries)->summary(match);
    all["robots"] = *(*queries)->robots(match);
    return all;
  };
  const json now = answers();
  ASSERT_EQ(now["history"][4]["total"], 40 * 6 * 2 + 14 * 6);
  {
    // The same rows as a 0004 database holds them.
    SQLite::Database file(path.string(), SQLite::OPEN_READWRITE);
    file.exec("DROP INDEX cycle_stats_by_match");
    file.exec("CREATE INDEX cycle_stats_by_robot ON cycle_stats (match_id, side, unum, cycle)");
    file.exec("PRAGMA user_version = 4");
  }
  EXPECT_EQ(answers(), now);
  {
    auto db = Database::open(path.string(), Database::Mode::Write);
    ASSERT_TRUE(db) << db.error().message;
    EXPECT_EQ(db->sqlite().execAndGet("SELECT COUNT(*) FROM cycle_stats").getInt(), 40 * 6);
  }
  EXPECT_EQ(answers(), now);
  remove();
}

}  // namespace
}  // namespace hamr::server::store
