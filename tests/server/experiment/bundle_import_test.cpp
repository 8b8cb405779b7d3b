// Importing shard bundles (docs/bundles.md): the report after all shards
// equals the report of the same games recorded by one manager, a second
// import changes nothing, and bundles of another plan or schema version are
// refused with nothing written. The bundles are written as run-shard writes
// them (writes::create with the shard's games, matches with history, the
// runner's game writes, the manifest), with synthetic outcomes derived from
// each game's seed, so the same game has the same outcome wherever it is
// recorded.
#include "server/experiment/bundle_import.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <stdlib.h>

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "server/experiment/bundle_manifest.hpp"
#include "server/experiment/experiment_store.hpp"
#include "server/experiment/experiments.hpp"
#include "server/experiment/shard.hpp"
#include "server/net/event_hub.hpp"
#include "server/store/migrations.hpp"
#include "server/store/recorder.hpp"
#include "server/store/telemetry_writer.hpp"

namespace hamr::server::experiment {
namespace {

using nlohmann::json;

class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "hamr-bundle-XXXXXX").string();
    if (mkdtemp(pattern.data()) != nullptr) {
      path_ = pattern;
    }
  }
  ~ScratchDir() {
    std::error_code error;
    std::filesystem::remove_all(path_, error);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// The experiments of these tests run no games: reports and imports only.
class NoGamesHost : public GameHost {
 public:
  tl::expected<std::int64_t, std::string> start_game(const match::MatchConfig&, Ended,
                                                     CycleWatch) override {
    return tl::make_unexpected(std::string("this test plays no games"));
  }
  tl::expected<void, std::string> inject_task(std::int64_t, rcss::Side, const json&) override {
    return tl::make_unexpected(std::string("this test plays no games"));
  }
  tl::expected<void, std::string> kill_robot(std::int64_t, rcss::Side, int) override {
    return tl::make_unexpected(std::string("this test plays no games"));
  }
  void release_game(std::int64_t, int) override {}
  void stop_game(std::int64_t) override {}
  std::optional<json> game_summary(std::int64_t) override { return std::nullopt; }
};

Plan small_plan(std::uint32_t seed = 7) {
  json arms = json::array();
  for (int a = 0; a < 2; ++a) {
    arms.push_back({{"name", "arm-" + std::to_string(a)},
                    {"games", 3},
                    {"server", {{"half_time", 5}}},
                    {"left", {{"name", "HAMR"}, {"players", 3}}},
                    {"right", {{"name", "Reactive"}, {"architecture", "reactive"},
                               {"players", 3}}}});
  }
  auto plan = parse_plan_document(
      {{"name", "small"}, {"studied", "HAMR"}, {"seed", seed}, {"arms", arms}}, "", 0, 1);
  EXPECT_TRUE(plan);
  return *plan;
}

// A manager's store and the experiments over it.
struct Store {
  explicit Store(const std::filesystem::path& file)
      : writer(std::move(*store::TelemetryWriter::open(file.string()))) {
    Experiments::Options options;
    options.bootstrap_resamples = 200;
    options.matches_dir = file.parent_path() / "matches";
    experiments = std::make_unique<Experiments>(
        host, *writer, hub, std::move(*ExperimentQueries::open(writer->uri())), options);
  }
  ~Store() { experiments->shutdown(); }

  template <class F>
  auto write(F&& work) {
    return writer->call(std::forward<F>(work)).get();
  }

  NoGamesHost host;
  net::EventHub hub;
  std::unique_ptr<store::TelemetryWriter> writer;
  std::unique_ptr<Experiments> experiments;
};

// A game's outcome, from its seed: the same game scores the same anywhere.
GameOutcome outcome_of(const GameSpec& game) {
  GameOutcome outcome;
  outcome.state = "finished";
  outcome.studied_score = static_cast<int>(game.seed % 4);
  outcome.opponent_score = static_cast<int>(game.seed / 4 % 3);
  outcome.cycles = 100;
  outcome.summary = json{{"messages", {{"left", {{"coordinator", {{"sent", game.seed % 50}}}}}}},
                         {"tasks", {{"injected", 1}, {"completed", game.seed % 2}}},
                         {"kills", json::array()},
                         {"possession", {{"left", 40}, {"right", 60}}}};
  return outcome;
}

// Records game `game` of experiment `id` as the runner does: its match with
// some history (events, messages, robots), started, ended with its outcome.
void record_game(store::Database& db, std::int64_t id, const GameSpec& game) {
  SQLite::Statement match(db.sqlite(),
                          "INSERT INTO matches (status, created_at, config, seed, left_name, "
                          "left_architecture, right_name, right_architecture, cycle) VALUES "
                          "('finished', '2026-12-24T00:00:00Z', '{}', ?, 'HAMR', 'hamr', "
                          "'Reactive', 'reactive', 100)");
  match.bind(1, static_cast<std::int64_t>(game.seed));
  match.exec();
  const std::int64_t match_id = db.sqlite().getLastInsertRowid();
  for (int unum = 1; unum <= 3; ++unum) {
    SQLite::Statement robot(db.sqlite(),
                            "INSERT INTO robots (match_id, side, unum, team) VALUES (?, 'left', "
                            "?, 'HAMR')");
    robot.bind(1, match_id);
    robot.bind(2, unum);
    robot.exec();
  }
  for (int cycle = 0; cycle < 5; ++cycle) {
    SQLite::Statement event(db.sqlite(),
                            "INSERT INTO events (match_id, cycle, kind, data) VALUES (?, ?, "
                            "'play_mode', ?)");
    event.bind(1, match_id);
    event.bind(2, cycle);
    event.bind(3, json{{"seed", game.seed}, {"cycle", cycle}}.dump());
    event.exec();
    SQLite::Statement message(db.sqlite(),
                              "INSERT INTO messages (match_id, cycle, side, unum, direction, "
                              "layer, kind, text) VALUES (?, ?, 'left', 2, 'sent', NULL, 'ut', "
                              "?)");
    message.bind(1, match_id);
    message.bind(2, cycle);
    message.bind(3, "a" + std::to_string(cycle));
    message.exec();
  }
  ASSERT_TRUE(writes::game_started(db, id, game, match_id));
  ASSERT_TRUE(writes::game_ended(db, id, game, outcome_of(game)));
}

// Writes shard `shard` of `of` of `plan` as run-shard does; its directory.
std::filesystem::path write_bundle(const std::filesystem::path& root, const Plan& plan,
                                   int shard, int of) {
  const auto directory = root / ("shard-" + std::to_string(shard));
  std::filesystem::create_directories(directory / "matches" / "1");
  std::ofstream(directory / "matches" / "1" / "game.rcg") << "ULG6\n";
  const auto games = shard_games(plan, shard, of);
  {
    auto writer = store::TelemetryWriter::open((directory / kBundleDatabase).string());
    EXPECT_TRUE(writer);
    (*writer)
        ->call([&](store::Recorder& recorder) -> store::Result<void> {
          auto id = writes::create(recorder.database(), plan, games);
          for (const auto& game : games) {
            record_game(recorder.database(), *id, game);
          }
          return writes::ended(recorder.database(), *id, "finished", std::nullopt);
        })
        .get();
  }
  BundleManifest manifest;
  manifest.plan_name = plan.name;
  manifest.plan_digest = plan_digest(plan);
  manifest.shard = shard;
  manifest.of = of;
  for (const auto& game : games) {
    manifest.games.emplace_back(game.arm, game.game);
  }
  manifest.schema_version = store::latest_schema_version();
  manifest.program_version = program_version();
  EXPECT_TRUE(write_manifest(directory, manifest));
  return directory;
}

// The report without what differs between two databases by nature: ids and
// timestamps.
json comparable(json report) {
  for (const char* field : {"id", "created_at", "ended_at"}) {
    report["experiment"].erase(field);
  }
  return report;
}

json import_body(const std::vector<std::filesystem::path>& bundles) {
  json paths = json::array();
  for (const auto& path : bundles) {
    paths.push_back(path.string());
  }
  return {{"bundles", paths}};
}

// Every table's rows, as text: what "nothing changed" compares.
std::string dump_tables(const std::filesystem::path& file) {
  SQLite::Database db(file.string(), SQLite::OPEN_READONLY);
  std::string text;
  SQLite::Statement tables(db, "SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name");
  while (tables.executeStep()) {
    const std::string name = tables.getColumn(0).getString();
    SQLite::Statement rows(db, "SELECT * FROM \"" + name + "\"");
    while (rows.executeStep()) {
      text += name + ":";
      for (int c = 0; c < rows.getColumnCount(); ++c) {
        text += rows.getColumn(c).isNull() ? "NULL" : rows.getColumn(c).getString();
        text += '|';
      }
      text += '\n';
    }
  }
  return text;
}

class BundleImportTest : public ::testing::Test {
 protected:
  ScratchDir scratch;
  const Plan plan = small_plan();
  const std::filesystem::path shard0 = write_bundle(scratch.path() / "bundles", plan, 0, 2);
  const std::filesystem::path shard1 = write_bundle(scratch.path() / "bundles", plan, 1, 2);
};

TEST_F(BundleImportTest, AllShardsImportedGiveTheReportOfTheLocalRun) {
  // The local run: one manager records every game.
  Store local(scratch.path() / "local.db");
  const auto local_id = local.write([&](store::Recorder& recorder) -> store::Result<std::int64_t> {
    auto id = writes::create(recorder.database(), plan);
    for (const auto& game : plan_games(plan)) {
      record_game(recorder.database(), *id, game);
    }
    (void)writes::ended(recorder.database(), *id, "finished", std::nullopt);
    return id;
  });
  ASSERT_TRUE(local_id);
  auto local_report = local.experiments->experiment_report(*local_id);
  ASSERT_TRUE(local_report);

  Store manager(scratch.path() / "manager.db");
  // A match of its own first, so the imported ones get other ids.
  manager.write([](store::Recorder& recorder) -> store::Result<void> {
    recorder.database().sqlite().exec(
        "INSERT INTO matches (created_at, config, seed, left_name, left_architecture, "
        "right_name, right_architecture) VALUES ('x', '{}', 1, 'a', 'hamr', 'b', 'hamr')");
    return {};
  });
  auto first = manager.experiments->import_bundles(import_body({shard0}));
  ASSERT_TRUE(first) << first.error().to_json().dump();
  EXPECT_TRUE((*first)["created"].get<bool>());
  EXPECT_EQ((*first)["experiment"]["status"], "stopped") << first->dump();
  EXPECT_EQ((*first)["experiment"]["progress"]["pending"], 3);
  EXPECT_EQ((*first)["bundles"][0]["imported"], 3);
  const auto id = (*first)["experiment"]["id"].get<std::int64_t>();

  auto second = manager.experiments->import_bundles(import_body({shard1}));
  ASSERT_TRUE(second) << second.error().to_json().dump();
  EXPECT_FALSE((*second)["created"].get<bool>());
  EXPECT_EQ((*second)["experiment"]["id"], id);
  EXPECT_EQ((*second)["experiment"]["status"], "finished");
  EXPECT_EQ((*second)["bundles"][0],
            json({{"path", shard1.string()}, {"shard", 1}, {"of", 2}, {"games", 3},
                  {"imported", 3}, {"already", 0}, {"unplayed", 0}}));

  auto report = manager.experiments->experiment_report(id);
  ASSERT_TRUE(report);
  EXPECT_EQ(comparable(*report), comparable(*local_report));
  EXPECT_EQ((*report)["arms"][0]["n"], 3) << report->dump();

  // Each game's match came along with its history, under a new id.
  auto experiment = manager.experiments->experiment(id);
  ASSERT_TRUE(experiment);
  SQLite::Database db((scratch.path() / "manager.db").string(), SQLite::OPEN_READONLY);
  std::set<std::int64_t> matches;
  for (const auto& game : (*experiment)["games"]) {
    const auto match = game["match"].get<std::int64_t>();
    matches.insert(match);
    EXPECT_GT(match, 1);
    const auto count = [&](const char* table) {
      SQLite::Statement rows(db, std::string("SELECT COUNT(*) FROM ") + table +
                                     " WHERE match_id = ?");
      rows.bind(1, match);
      rows.executeStep();
      return rows.getColumn(0).getInt();
    };
    EXPECT_EQ(count("events"), 5);
    EXPECT_EQ(count("messages"), 5);
    EXPECT_EQ(count("robots"), 3);
    SQLite::Statement seed(db, "SELECT seed FROM matches WHERE id = ?");
    seed.bind(1, match);
    ASSERT_TRUE(seed.executeStep());
    EXPECT_EQ(seed.getColumn(0).getInt64(), game["seed"].get<std::int64_t>());
  }
  EXPECT_EQ(matches.size(), 6U);
  // The bundle's first match folder is now the folder of its new match.
  SQLite::Statement first_match(db,
                                "SELECT match_id FROM experiment_games WHERE arm = 0 AND game = 0");
  ASSERT_TRUE(first_match.executeStep());
  EXPECT_TRUE(std::filesystem::exists(scratch.path() / "matches" /
                                      std::to_string(first_match.getColumn(0).getInt64()) /
                                      "game.rcg"));
}

TEST_F(BundleImportTest, ImportingTheSameBundlesAgainChangesNothing) {
  const auto file = scratch.path() / "manager.db";
  Store manager(file);
  auto first = manager.experiments->import_bundles(import_body({shard0, shard1}));
  ASSERT_TRUE(first) << first.error().to_json().dump();
  ASSERT_TRUE(manager.writer->flush());
  const std::string before = dump_tables(file);

  auto again = manager.experiments->import_bundles(import_body({shard1, shard0}));
  ASSERT_TRUE(again) << again.error().to_json().dump();
  EXPECT_FALSE((*again)["created"].get<bool>());
  for (const auto& bundle : (*again)["bundles"]) {
    EXPECT_EQ(bundle["imported"], 0);
    EXPECT_EQ(bundle["already"], 3);
  }
  ASSERT_TRUE(manager.writer->flush());
  EXPECT_EQ(dump_tables(file), before);
}

TEST_F(BundleImportTest, ABundleOfAnotherPlanIsRefusedAndNothingIsWritten) {
  const auto other = write_bundle(scratch.path() / "other", small_plan(8), 0, 2);
  const auto file = scratch.path() / "manager.db";
  Store manager(file);
  ASSERT_TRUE(manager.writer->flush());
  const std::string before = dump_tables(file);

  auto mixed = manager.experiments->import_bundles(import_body({shard0, other}));
  ASSERT_FALSE(mixed);
  EXPECT_EQ(mixed.error().status, 409U);
  EXPECT_EQ(mixed.error().code, "bundle.plan_mismatch");
  EXPECT_NE(mixed.error().message.find(other.string()), std::string::npos) << mixed.error().message;
  ASSERT_TRUE(manager.writer->flush());
  EXPECT_EQ(dump_tables(file), before);

  // Into a named experiment of another plan.
  auto imported = manager.experiments->import_bundles(import_body({other}));
  ASSERT_TRUE(imported);
  json named = import_body({shard0});
  named["experiment"] = (*imported)["experiment"]["id"];
  auto refused = manager.experiments->import_bundles(named);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().code, "bundle.plan_mismatch");
  EXPECT_EQ(refused.error().status, 409U);
}

TEST_F(BundleImportTest, ABundleOfAnotherSchemaVersionIsRefused) {
  Store manager(scratch.path() / "manager.db");
  // The manifest says so...
  auto manifest = read_manifest(shard0);
  ASSERT_TRUE(manifest);
  manifest->schema_version = store::latest_schema_version() + 1;
  ASSERT_TRUE(write_manifest(shard0, *manifest));
  auto newer = manager.experiments->import_bundles(import_body({shard0}));
  ASSERT_FALSE(newer);
  EXPECT_EQ(newer.error().status, 409U);
  EXPECT_EQ(newer.error().code, "bundle.schema_mismatch");
  EXPECT_EQ(newer.error().message,
            "bundle " + shard0.string() + " has schema version " +
                std::to_string(store::latest_schema_version() + 1) + ", this manager's is " +
                std::to_string(store::latest_schema_version()) +
                ": import it with a manager of the version that wrote it");
  // ...or only its database does.
  {
    SQLite::Database db((shard1 / kBundleDatabase).string(), SQLite::OPEN_READWRITE);
    db.exec("PRAGMA user_version = " + std::to_string(store::latest_schema_version() - 1));
  }
  auto older = manager.experiments->import_bundles(import_body({shard1}));
  ASSERT_FALSE(older);
  EXPECT_EQ(older.error().code, "bundle.schema_mismatch");
  auto list = manager.experiments->list_experiments({});
  ASSERT_TRUE(list);
  EXPECT_EQ((*list)["total"], 0);
}

TEST_F(BundleImportTest, AnIncompleteOrForeignBundleIsInvalid) {
  Store manager(scratch.path() / "manager.db");
  std::filesystem::remove(shard0 / kBundleManifest);
  auto incomplete = manager.experiments->import_bundles(import_body({shard0}));
  ASSERT_FALSE(incomplete);
  EXPECT_EQ(incomplete.error().status, 400U);
  EXPECT_EQ(incomplete.error().code, "bundle.invalid");
  EXPECT_NE(incomplete.error().message.find("a shard that did not finish writes none"),
            std::string::npos);
  // A manifest that names another plan than the database holds.
  auto manifest = read_manifest(shard1);
  ASSERT_TRUE(manifest);
  manifest->plan_digest = plan_digest(small_plan(9));
  ASSERT_TRUE(write_manifest(shard1, *manifest));
  auto foreign = manager.experiments->import_bundles(import_body({shard1}));
  ASSERT_FALSE(foreign);
  EXPECT_EQ(foreign.error().code, "bundle.invalid");
  EXPECT_NE(foreign.error().message.find("another plan than the one its manifest names"),
            std::string::npos);
  // Requests.
  EXPECT_EQ(manager.experiments->import_bundles(json{{"bundles", {"relative/dir"}}}).error().code,
            "request.invalid");
  EXPECT_EQ(manager.experiments->import_bundles(json{{"bundles", json::array()}}).error().code,
            "request.invalid");
  EXPECT_EQ(manager.experiments->import_bundles(json{{"bundle", "/x"}}).error().details.size(),
            2U);
}

TEST_F(BundleImportTest, ARunningExperimentOfThePlanIsNotImportedInto) {
  Store manager(scratch.path() / "manager.db");
  // Recorded but never started here: it stays running, as if its runner played.
  auto id = manager.write([&](store::Recorder& recorder) {
    return writes::create(recorder.database(), plan);
  });
  ASSERT_TRUE(id);
  auto refused = manager.experiments->import_bundles(import_body({shard0}));
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().status, 409U);
  EXPECT_EQ(refused.error().code, "experiment.running");
}

}  // namespace
}  // namespace hamr::server::experiment
