// The experiments' record at a manager's start (docs/experiments.md, Resume
// and Stop): the games a previous manager left running go back in line when
// their experiment still runs, and are recorded stopped when it was stopped;
// finished games are kept as they were either way.
#include "server/experiment/experiment_store.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include <SQLiteCpp/Database.h>

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "server/experiment/plan.hpp"
#include "server/store/migrations.hpp"
#include "server/store/recorder.hpp"
#include "server/store/telemetry_writer.hpp"

namespace hamr::server::experiment {
namespace {

using nlohmann::json;

// A plan of one arm of three small games.
Plan three_games() {
  const json document = {
      {"name", "three"},
      {"studied", "HAMR"},
      {"seed", 7},
      {"arms", json::array({{{"name", "a"},
                             {"games", 3},
                             {"server", {{"half_time", 5}}},
                             {"left", {{"name", "HAMR"}, {"players", 3}}},
                             {"right", {{"name", "Reactive"},
                                        {"architecture", "reactive"},
                                        {"players", 3}}}}})}};
  auto plan = parse_plan_document(document, "", 1, 1);
  EXPECT_TRUE(plan) << plan.error().to_json().dump();
  return *plan;
}

class ExperimentStoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto writer = store::TelemetryWriter::open(":memory:");
    ASSERT_TRUE(writer) << writer.error().message;
    writer_ = std::move(*writer);
    auto queries = ExperimentQueries::open(writer_->uri());
    ASSERT_TRUE(queries) << queries.error().message;
    queries_ = std::move(*queries);
  }

  // Records the experiment of `plan` as a runner had when its manager
  // ended: game 0 finished 2:1, games 1 and 2 running, then the experiment
  // `status` ("running", or "stopped" by a request the games did not see
  // the end of). Its id.
  std::int64_t record_interrupted(const Plan& plan, const std::string& status) {
    auto id = writer_
                  ->call([&plan, &status](store::Recorder& recorder) -> store::Result<std::int64_t> {
                    auto created = writes::create(recorder.database(), plan);
                    if (!created) {
                      return created;
                    }
                    const auto games = plan_games(plan);
                    for (const auto& game : games) {
                      store::NewMatch row;
                      row.config = json::object();
                      row.seed = game.seed;
                      row.left_name = "HAMR";
                      row.left_architecture = "hamr";
                      row.right_name = "Reactive";
                      row.right_architecture = "reactive";
                      auto match = recorder.create_match(row);
                      if (!match) {
                        return tl::make_unexpected(match.error());
                      }
                      (void)writes::game_started(recorder.database(), *created, game, *match);
                    }
                    GameOutcome outcome;
                    outcome.state = "finished";
                    outcome.studied_score = 2;
                    outcome.opponent_score = 1;
                    outcome.cycles = 100;
                    (void)writes::game_ended(recorder.database(), *created, games[0], outcome);
                    if (status != "running") {
                      (void)writes::ended(recorder.database(), *created, status, std::nullopt);
                    }
                    return created;
                  })
                  .get();
    EXPECT_TRUE(id) << id.error().message;
    return *id;
  }

  // The games' states, by game index.
  std::map<int, std::string> states(std::int64_t id) {
    auto games = queries_->games(id);
    EXPECT_TRUE(games) << games.error().message;
    std::map<int, std::string> out;
    for (const auto& game : *games) {
      out[game.spec.game] = game.state;
    }
    return out;
  }

  std::vector<std::int64_t> requeue() {
    auto ids = writer_
                   ->call([](store::Recorder& recorder) {
                     return writes::requeue_interrupted(recorder.database());
                   })
                   .get();
    EXPECT_TRUE(ids) << ids.error().message;
    return *ids;
  }

  std::unique_ptr<store::TelemetryWriter> writer_;
  std::unique_ptr<ExperimentQueries> queries_;
};

TEST_F(ExperimentStoreTest, ARunningExperimentsInterruptedGamesArePlayedAgain) {
  const auto id = record_interrupted(three_games(), "running");
  EXPECT_EQ(requeue(), std::vector<std::int64_t>{id});
  EXPECT_EQ(states(id), (std::map<int, std::string>{{0, "finished"}, {1, "pending"}, {2, "pending"}}));
}

// Stopped, then the manager ended (SIGKILL, or a shutdown that no longer
// records its games' ends) before the stopped games did: they are not left
// running for ever, nor played again.
TEST_F(ExperimentStoreTest, AStoppedExperimentsGamesLeftRunningAreRecordedStopped) {
  const auto stopped = record_interrupted(three_games(), "stopped");
  const auto running = record_interrupted(three_games(), "running");
  EXPECT_EQ(requeue(), std::vector<std::int64_t>{running});
  EXPECT_EQ(states(stopped),
            (std::map<int, std::string>{{0, "finished"}, {1, "stopped"}, {2, "stopped"}}));
  const auto object = queries_->experiment(stopped, true);
  ASSERT_TRUE(object) << object.error().message;
  EXPECT_EQ((*object)["status"], "stopped");
  EXPECT_EQ((*object)["progress"].value("running", -1), 0) << object->dump();
  EXPECT_EQ((*object)["progress"].value("stopped", -1), 2) << object->dump();
  // The finished game keeps its outcome.
  EXPECT_EQ((*object)["games"][0].value("goal_diff", 0), 1) << object->dump();
}

// A database of schema 0003 (experiments before their games kept a summary)
// holding an experiment opens in place: its games read back as they were,
// with no summary, and its running experiment resumes its running game.
TEST(ExperimentMigrationTest, AnExperimentOfSchemaThreeReadsBackAfterTheUpgrade) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("hamr-experiment-0003-" + std::to_string(::getpid()) + ".db");
  std::filesystem::remove(path);
  {
    SQLite::Database old(path.string(), SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE);
    for (const auto& migration : store::embedded_migrations()) {
      if (migration.version <= 3) {
        old.exec(std::string(migration.sql));
      }
    }
    old.exec("PRAGMA user_version = 3");
    old.exec(
        "INSERT INTO matches (id, created_at, config, seed, left_name, left_architecture, "
        "right_name, right_architecture, status, cycle, left_score, right_score) VALUES "
        "(1, 't', '{}', 11, 'HAMR', 'hamr', 'Reactive', 'reactive', 'finished', 6000, 1, 3), "
        "(2, 't', '{}', 12, 'Reactive', 'reactive', 'HAMR', 'hamr', 'running', 40, 0, 0)");
    old.exec(
        "INSERT INTO experiments (id, name, created_at, plan, studied, seed, side_policy, "
        "parallel) VALUES (1, 'three', 't', '" +
        plan_to_json(three_games()).dump() + "', 'HAMR', 7, 'alternate', 1)");
    old.exec(
        "INSERT INTO experiment_arms (experiment_id, arm, name, config, games) "
        "VALUES (1, 0, 'a', '{}', 3)");
    old.exec(
        "INSERT INTO experiment_games (experiment_id, arm, game, seed, studied_side, state, "
        "match_id, attempts, studied_score, opponent_score, goal_diff, cycles) VALUES "
        "(1, 0, 0, 11, 'left', 'finished', 1, 1, 1, 3, -2, 6000), "
        "(1, 0, 1, 12, 'right', 'running', 2, 1, NULL, NULL, NULL, NULL), "
        "(1, 0, 2, 13, 'left', 'pending', NULL, 0, NULL, NULL, NULL, NULL)");
  }
  {
    auto writer = store::TelemetryWriter::open(path.string());
    ASSERT_TRUE(writer) << writer.error().message;
    auto queries = ExperimentQueries::open((*writer)->uri());
    ASSERT_TRUE(queries) << queries.error().message;
    auto object = (*queries)->experiment(1, true);
    ASSERT_TRUE(object) << object.error().message;
    const json& first = (*object)["games"][0];
    EXPECT_EQ(first.value("state", ""), "finished");
    EXPECT_EQ(first.value("goal_diff", 0), -2);
    EXPECT_EQ(first.value("seed", 0), 11);
    EXPECT_TRUE(first["messages"].is_null()) << first.dump();
    EXPECT_EQ((*object)["progress"].value("running", 0), 1) << object->dump();
    auto resumed = (*writer)
                       ->call([](store::Recorder& recorder) {
                         return writes::requeue_interrupted(recorder.database());
                       })
                       .get();
    ASSERT_TRUE(resumed) << resumed.error().message;
    EXPECT_EQ(*resumed, std::vector<std::int64_t>{1});
    auto games = (*queries)->games(1);
    ASSERT_TRUE(games) << games.error().message;
    EXPECT_EQ((*games)[1].state, "pending");
    EXPECT_EQ((*games)[1].spec.seed, 12U);
    EXPECT_EQ((*games)[1].spec.studied_side, rcss::Side::Right);
  }
  std::filesystem::remove(path);
  std::filesystem::remove(path.string() + "-wal");
  std::filesystem::remove(path.string() + "-shm");
}

}  // namespace
}  // namespace hamr::server::experiment
