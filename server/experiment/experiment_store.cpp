#include "server/experiment/experiment_store.hpp"

#include <fmt/chrono.h>
#include <fmt/format.h>

#include <chrono>
#include <exception>
#include <utility>

#include <SQLiteCpp/Statement.h>
#include <SQLiteCpp/VariadicBind.h>

#include "server/match/match_state.hpp"

namespace hamr::server::experiment {

using nlohmann::json;

namespace {

std::string now_utc() {
  const auto now = std::chrono::floor<std::chrono::seconds>(std::chrono::system_clock::now());
  return fmt::format("{:%Y-%m-%dT%H:%M:%SZ}", now);
}

json text_or_null(const SQLite::Column& column) {
  return column.isNull() ? json(nullptr) : json(column.getString());
}

json int_or_null(const SQLite::Column& column) {
  return column.isNull() ? json(nullptr) : json(column.getInt64());
}

store::StoreError not_found(std::int64_t id) {
  return {kExperimentNotFound, fmt::format("no experiment {}", id)};
}

// A game's "messages" and "auction" (the studied team's and the
// opponent's), "tasks", "kills" and "possession" (shares of the play_on
// cycles) from its stored match summary; null without one.
void add_summary(json& game, const std::string& studied_side, const SQLite::Column& column) {
  const json summary =
      column.isNull() ? json() : json::parse(column.getString(), nullptr, false);
  if (!summary.is_object()) {
    game["messages"] = nullptr;
    game["tasks"] = nullptr;
    game["kills"] = nullptr;
    game["possession"] = nullptr;
    game["auction"] = nullptr;
    return;
  }
  const std::string other = studied_side == "left" ? "right" : "left";
  const json possession = summary.value("possession", json::object());
  const int studied = possession.value(studied_side, 0);
  const int opponent = possession.value(other, 0);
  game["possession"] =
      studied + opponent > 0
          ? json{{"studied", static_cast<double>(studied) / (studied + opponent)},
                 {"opponent", static_cast<double>(opponent) / (studied + opponent)},
                 {"cycles", {{"studied", studied}, {"opponent", opponent}}}}
          : json(nullptr);
  const json auction = summary.value("auction", json::object());
  game["auction"] = {{"studied", auction.value(studied_side, json::object())},
                     {"opponent", auction.value(other, json::object())}};
  const json messages = summary.value("messages", json::object());
  game["messages"] = {{"studied", messages.value(studied_side, json::object())},
                      {"opponent", messages.value(other, json::object())}};
  game["tasks"] = summary.value("tasks", json::object());
  game["kills"] = summary.value("kills", json::array());
}

// Message totals over layers of one team's per-layer counts.
json message_totals(const json& layers) {
  long long sent = 0, heard = 0, blocked = 0;
  if (layers.is_object()) {
    for (const auto& [layer, counts] : layers.items()) {
      sent += counts.value("sent", 0LL);
      heard += counts.value("heard", 0LL);
      blocked += counts.value("blocked", 0LL);
    }
  }
  return {{"sent", sent}, {"heard", heard}, {"blocked", blocked}};
}

}  // namespace

json report_csv_row(std::int64_t experiment, const json& game) {
  json row = game;
  row["experiment"] = experiment;
  if (game["messages"].is_object()) {
    for (const char* team : {"studied", "opponent"}) {
      const json totals = message_totals(game["messages"][team]);
      for (const char* kind : {"sent", "heard", "blocked"}) {
        row[fmt::format("{}_{}", team, kind)] = totals[kind];
      }
    }
    row["tasks_completed"] = game["tasks"].value("completed", 0);
    row["tasks_failed"] = game["tasks"].value("failed", 0);
    row["kills"] = game["kills"].size();
    json delays = json::array();
    for (const auto& kill : game["kills"]) {
      delays.push_back(kill.value("reawarded_after_cycles", json()));
    }
    row["reawarded_after_cycles"] = delays;
    if (game["possession"].is_object()) {
      row["studied_possession"] = game["possession"]["studied"];
    }
    if (game["auction"].is_object()) {
      for (const char* kind : {"bids", "awards", "reawards"}) {
        row[fmt::format("studied_{}", kind)] = game["auction"]["studied"].value(kind, json());
      }
    }
  }
  return row;
}

namespace {

// The statement is the connection's cached one; reset on the way out so no
// read keeps a snapshot open.
struct ResetOnExit {
  store::Database& db;
  ~ResetOnExit() { db.reset_statements(); }
};

}  // namespace

namespace writes {

// Writes throw on a storage failure: the writer rolls the whole batch back
// and hands the waiter the exception, so nothing half-written is kept.
store::Result<std::int64_t> create(store::Database& db, const Plan& plan) {
  return create(db, plan, plan_games(plan));
}

store::Result<std::int64_t> create(store::Database& db, const Plan& plan,
                                   const std::vector<GameSpec>& games) {
  auto& experiment = db.statement(
      "INSERT INTO experiments (name, created_at, plan, studied, seed, side_policy, parallel) "
      "VALUES (?, ?, ?, ?, ?, ?, ?)");
  SQLite::bind(experiment, plan.name, now_utc(), plan_to_json(plan).dump(), plan.studied,
               static_cast<std::int64_t>(plan.seed), std::string(to_string(plan.sides)),
               plan.parallel);
  experiment.exec();
  const std::int64_t id = db.sqlite().getLastInsertRowid();
  const json document = plan_to_json(plan);
  for (std::size_t a = 0; a < plan.arms.size(); ++a) {
    json config = document["arms"][a];
    config.erase("name");
    config.erase("games");
    auto& arm = db.statement(
        "INSERT INTO experiment_arms (experiment_id, arm, name, config, games) "
        "VALUES (?, ?, ?, ?, ?)");
    SQLite::bind(arm, id, static_cast<int>(a), plan.arms[a].name, config.dump(),
                 plan.arms[a].games);
    arm.exec();
  }
  for (const GameSpec& game : games) {
    auto& row = db.statement(
        "INSERT INTO experiment_games (experiment_id, arm, game, seed, studied_side) "
        "VALUES (?, ?, ?, ?, ?)");
    SQLite::bind(row, id, game.arm, game.game, static_cast<std::int64_t>(game.seed),
                 std::string(match::side_name(game.studied_side)));
    row.exec();
  }
  return id;
}

store::Result<void> game_started(store::Database& db, std::int64_t experiment,
                                 const GameSpec& game, std::int64_t match) {
  auto& update = db.statement(
      "UPDATE experiment_games SET state = 'running', match_id = ?, attempts = attempts + 1, "
      "studied_score = NULL, opponent_score = NULL, goal_diff = NULL, cycles = NULL, "
      "summary = NULL "
      "WHERE experiment_id = ? AND arm = ? AND game = ?");
  SQLite::bind(update, match, experiment, game.arm, game.game);
  update.exec();
  return {};
}

store::Result<void> game_ended(store::Database& db, std::int64_t experiment, const GameSpec& game,
                               const GameOutcome& outcome) {
  auto& update = db.statement(
      "UPDATE experiment_games SET state = ?, studied_score = ?, opponent_score = ?, "
      "goal_diff = ?, cycles = ?, summary = ? WHERE experiment_id = ? AND arm = ? AND game = ?");
  update.bind(1, outcome.state);
  if (outcome.state == "finished") {
    update.bind(2, outcome.studied_score);
    update.bind(3, outcome.opponent_score);
    update.bind(4, outcome.studied_score - outcome.opponent_score);
    update.bind(5, outcome.cycles);
  } else {
    update.bind(2);
    update.bind(3);
    update.bind(4);
    update.bind(5);
  }
  if (outcome.state == "finished" && outcome.summary) {
    update.bind(6, outcome.summary->dump());
  } else {
    update.bind(6);
  }
  update.bind(7, experiment);
  update.bind(8, game.arm);
  update.bind(9, game.game);
  update.exec();
  return {};
}

store::Result<void> ended(store::Database& db, std::int64_t experiment, const std::string& status,
                          const std::optional<std::string>& error) {
  auto& update = db.statement(
      "UPDATE experiments SET status = ?, ended_at = COALESCE(ended_at, ?), "
      "error = COALESCE(?, error) WHERE id = ? AND status = 'running'");
  update.bind(1, status);
  update.bind(2, now_utc());
  if (error) {
    update.bind(3, *error);
  } else {
    update.bind(3);
  }
  update.bind(4, experiment);
  update.exec();
  return {};
}

store::Result<std::vector<std::int64_t>> requeue_interrupted(store::Database& db) {
  db.sqlite().exec(
      "UPDATE experiment_games SET state = 'pending' WHERE state = 'running' AND experiment_id IN "
      "(SELECT id FROM experiments WHERE status = 'running')");
  // An experiment stopped while its games still ran (the manager ended
  // before they did): nobody plays them again, and its record is over.
  db.sqlite().exec(
      "UPDATE experiment_games SET state = 'stopped' WHERE state = 'running' AND experiment_id IN "
      "(SELECT id FROM experiments WHERE status <> 'running')");
  std::vector<std::int64_t> ids;
  SQLite::Statement running(db.sqlite(),
                            "SELECT id FROM experiments WHERE status = 'running' ORDER BY id");
  while (running.executeStep()) {
    ids.push_back(running.getColumn(0).getInt64());
  }
  return ids;
}

}  // namespace writes

store::Result<std::unique_ptr<ExperimentQueries>> ExperimentQueries::open(const std::string& uri) {
  auto db = store::Database::open(uri, store::Database::Mode::Read);
  if (!db) {
    return tl::make_unexpected(db.error());
  }
  return std::make_unique<ExperimentQueries>(std::move(*db));
}

ExperimentQueries::ExperimentQueries(store::Database db) : db_(std::move(db)) {}

store::Result<json> ExperimentQueries::experiment(std::int64_t id, bool games) {
  std::lock_guard lock(mutex_);
  try {
    db_.sqlite().exec("BEGIN");
    auto result = experiment_locked(id, games);
    db_.reset_statements();
    db_.sqlite().exec("COMMIT");
    return result;
  } catch (const std::exception& e) {
    db_.reset_statements();
    try {
      db_.sqlite().exec("ROLLBACK");
    } catch (const std::exception&) {
      // No transaction left to end.
    }
    return tl::make_unexpected(store::StoreError{store::kInternal, e.what()});
  }
}

store::Result<json> ExperimentQueries::experiment_locked(std::int64_t id, bool with_games) {
  ResetOnExit reset{db_};
  auto& row = db_.statement(
      "SELECT id, name, status, created_at, ended_at, error, studied, seed, side_policy, "
      "parallel, plan FROM experiments WHERE id = ?");
  row.bind(1, id);
  if (!row.executeStep()) {
    return tl::make_unexpected(not_found(id));
  }
  json object = {{"id", row.getColumn(0).getInt64()},
                 {"name", row.getColumn(1).getString()},
                 {"status", row.getColumn(2).getString()},
                 {"created_at", row.getColumn(3).getString()},
                 {"ended_at", text_or_null(row.getColumn(4))},
                 {"error", text_or_null(row.getColumn(5))},
                 {"studied", row.getColumn(6).getString()},
                 {"seed", row.getColumn(7).getInt64()},
                 {"sides", row.getColumn(8).getString()},
                 {"parallel", row.getColumn(9).getInt()},
                 {"plan", json::parse(row.getColumn(10).getString(), nullptr, false)}};
  json progress = {{"games", 0}, {"pending", 0}, {"running", 0},
                   {"finished", 0}, {"failed", 0}, {"stopped", 0}};
  auto& counts = db_.statement(
      "SELECT state, COUNT(*) FROM experiment_games WHERE experiment_id = ? GROUP BY state");
  counts.bind(1, id);
  int total = 0;
  while (counts.executeStep()) {
    const int n = counts.getColumn(1).getInt();
    progress[counts.getColumn(0).getString()] = n;
    total += n;
  }
  progress["games"] = total;
  object["progress"] = std::move(progress);
  if (with_games) {
    json items = json::array();
    auto& games = db_.statement(
        "SELECT g.arm, a.name, g.game, g.seed, g.studied_side, g.state, g.match_id, g.attempts, "
        "g.studied_score, g.opponent_score, g.goal_diff, g.cycles, g.summary "
        "FROM experiment_games g "
        "JOIN experiment_arms a ON a.experiment_id = g.experiment_id AND a.arm = g.arm "
        "WHERE g.experiment_id = ? ORDER BY g.arm, g.game");
    games.bind(1, id);
    while (games.executeStep()) {
      const std::string side = games.getColumn(4).getString();
      items.push_back({{"arm", games.getColumn(0).getInt()},
                       {"arm_name", games.getColumn(1).getString()},
                       {"game", games.getColumn(2).getInt()},
                       {"seed", games.getColumn(3).getInt64()},
                       {"studied_side", games.getColumn(4).getString()},
                       {"state", games.getColumn(5).getString()},
                       {"match", int_or_null(games.getColumn(6))},
                       {"attempts", games.getColumn(7).getInt()},
                       {"studied_score", int_or_null(games.getColumn(8))},
                       {"opponent_score", int_or_null(games.getColumn(9))},
                       {"goal_diff", int_or_null(games.getColumn(10))},
                       {"cycles", int_or_null(games.getColumn(11))}});
      add_summary(items.back(), side, games.getColumn(12));
    }
    object["games"] = std::move(items);
  }
  return object;
}

store::Result<json> ExperimentQueries::list(int limit, std::int64_t offset) {
  std::vector<std::int64_t> ids;
  std::int64_t total = 0;
  {
    std::lock_guard lock(mutex_);
    try {
      ResetOnExit reset{db_};
      total = db_.sqlite().execAndGet("SELECT COUNT(*) FROM experiments").getInt64();
      auto& page = db_.statement("SELECT id FROM experiments ORDER BY id DESC LIMIT ? OFFSET ?");
      page.bind(1, limit);
      page.bind(2, offset);
      while (page.executeStep()) {
        ids.push_back(page.getColumn(0).getInt64());
      }
    } catch (const std::exception& e) {
      return tl::make_unexpected(store::StoreError{store::kInternal, e.what()});
    }
  }
  json items = json::array();
  for (const std::int64_t id : ids) {
    if (auto object = experiment(id, false)) {
      items.push_back(std::move(*object));
    }
  }
  return json{{"items", std::move(items)}, {"total", total}, {"limit", limit}, {"offset", offset}};
}

store::Result<json> ExperimentQueries::plan(std::int64_t id) {
  std::lock_guard lock(mutex_);
  try {
    ResetOnExit reset{db_};
    auto& row = db_.statement("SELECT plan FROM experiments WHERE id = ?");
    row.bind(1, id);
    if (!row.executeStep()) {
      return tl::make_unexpected(not_found(id));
    }
    return json::parse(row.getColumn(0).getString());
  } catch (const std::exception& e) {
    return tl::make_unexpected(store::StoreError{store::kInternal, e.what()});
  }
}

store::Result<std::map<std::int64_t, json>> ExperimentQueries::links(
    const std::vector<std::int64_t>& matches) {
  std::map<std::int64_t, json> found;
  if (matches.empty()) {
    return found;
  }
  std::string list;
  for (const std::int64_t id : matches) {
    list += fmt::format("{}{}", list.empty() ? "" : ",", id);
  }
  std::lock_guard lock(mutex_);
  try {
    SQLite::Statement rows(db_.sqlite(),
                           "SELECT match_id, experiment_id, arm, game FROM experiment_games "
                           "WHERE match_id IN (" + list + ")");
    while (rows.executeStep()) {
      found[rows.getColumn(0).getInt64()] = {{"id", rows.getColumn(1).getInt64()},
                                             {"arm", rows.getColumn(2).getInt()},
                                             {"game", rows.getColumn(3).getInt()}};
    }
    return found;
  } catch (const std::exception& e) {
    return tl::make_unexpected(store::StoreError{store::kInternal, e.what()});
  }
}

store::Result<json> ExperimentQueries::auction_counts(std::int64_t match) {
  json counts;
  for (const char* side : {"left", "right"}) {
    counts[side] = {{"bids", 0}, {"awards", 0}, {"reawards", 0}};
  }
  std::lock_guard lock(mutex_);
  try {
    ResetOnExit reset{db_};
    auto& bids = db_.statement("SELECT side, COUNT(*) FROM bids WHERE match_id = ? GROUP BY side");
    bids.bind(1, match);
    while (bids.executeStep()) {
      if (counts.contains(bids.getColumn(0).getString())) {
        counts[bids.getColumn(0).getString()]["bids"] = bids.getColumn(1).getInt64();
      }
    }
    auto& awards = db_.statement(
        "SELECT side, COUNT(*), SUM(reassigned != 0) FROM awards WHERE match_id = ? "
        "GROUP BY side");
    awards.bind(1, match);
    while (awards.executeStep()) {
      if (counts.contains(awards.getColumn(0).getString())) {
        auto& side = counts[awards.getColumn(0).getString()];
        side["awards"] = awards.getColumn(1).getInt64();
        side["reawards"] = awards.getColumn(2).getInt64();
      }
    }
    return counts;
  } catch (const std::exception& e) {
    return tl::make_unexpected(store::StoreError{store::kInternal, e.what()});
  }
}

store::Result<std::vector<StoredGame>> ExperimentQueries::games(std::int64_t id) {
  std::lock_guard lock(mutex_);
  try {
    ResetOnExit reset{db_};
    std::vector<StoredGame> games;
    auto& rows = db_.statement(
        "SELECT arm, game, seed, studied_side, state, match_id FROM experiment_games "
        "WHERE experiment_id = ? ORDER BY arm, game");
    rows.bind(1, id);
    while (rows.executeStep()) {
      StoredGame game;
      game.spec.arm = rows.getColumn(0).getInt();
      game.spec.game = rows.getColumn(1).getInt();
      game.spec.seed = static_cast<std::uint32_t>(rows.getColumn(2).getInt64());
      game.spec.studied_side =
          rows.getColumn(3).getString() == "left" ? rcss::Side::Left : rcss::Side::Right;
      game.state = rows.getColumn(4).getString();
      if (!rows.getColumn(5).isNull()) {
        game.match = rows.getColumn(5).getInt64();
      }
      games.push_back(std::move(game));
    }
    return games;
  } catch (const std::exception& e) {
    return tl::make_unexpected(store::StoreError{store::kInternal, e.what()});
  }
}

const std::vector<std::string>& report_csv_columns() {
  static const std::vector<std::string> columns = {
      "experiment",     "arm",           "arm_name",         "game",
      "seed",           "studied_side",  "state",            "match",
      "attempts",       "studied_score", "opponent_score",   "goal_diff",
      "cycles",         "studied_sent",  "studied_heard",    "studied_blocked",
      "opponent_sent",  "opponent_heard", "opponent_blocked", "tasks_completed",
      "tasks_failed",   "kills",         "reawarded_after_cycles", "studied_possession",
      "studied_bids",   "studied_awards", "studied_reawards"};
  return columns;
}

}  // namespace hamr::server::experiment
