#include "server/store/queries.hpp"

#include <algorithm>
#include <exception>
#include <functional>
#include <tuple>
#include <map>
#include <utility>

#include <fmt/format.h>

#include "server/store/csv.hpp"
#include "server/store/message_tally.hpp"
#include "server/store/robot_id.hpp"
#include "server/store/task_agreement.hpp"
#include "server/store/task_lifecycle.hpp"

namespace hamr::server::store {

namespace {

using nlohmann::json;

json nullable_text(const SQLite::Column& column) {
  return column.isNull() ? json(nullptr) : json(column.getString());
}

json nullable_int(const SQLite::Column& column) {
  return column.isNull() ? json(nullptr) : json(column.getInt64());
}

json json_text(const SQLite::Column& column) {
  return json::parse(column.getString(), nullptr, false);
}

json robot_name(const SQLite::Column& side, const SQLite::Column& unum) {
  if (side.isNull() || unum.isNull()) return nullptr;
  return side.getString() + "-" + std::to_string(unum.getInt());
}

json page_of(json items, std::int64_t total, Page page) {
  return json{{"items", std::move(items)},
              {"total", total},
              {"limit", page.limit},
              {"offset", page.offset}};
}

constexpr const char* kMatchColumns =
    "id, status, created_at, started_at, ended_at, config, left_name, left_architecture, "
    "left_score, right_name, right_architecture, right_score, cycle, play_mode, error, "
    "player_port, trainer_port, coach_port";

// The match item of a row of kMatchColumns, with its parsed config.
json match_row(SQLite::Statement& row, json config) {
  json item{
      {"id", row.getColumn(0).getInt64()},
      {"status", row.getColumn(1).getString()},
      {"created_at", row.getColumn(2).getString()},
      {"started_at", nullable_text(row.getColumn(3))},
      {"ended_at", nullable_text(row.getColumn(4))},
      {"left",
       {{"name", row.getColumn(6).getString()},
        {"architecture", row.getColumn(7).getString()},
        {"score", row.getColumn(8).getInt()}}},
      {"right",
       {{"name", row.getColumn(9).getString()},
        {"architecture", row.getColumn(10).getString()},
        {"score", row.getColumn(11).getInt()}}},
      {"cycle", row.getColumn(12).getInt()},
      {"play_mode", row.getColumn(13).getString()},
      {"error", nullable_text(row.getColumn(14))},
      {"ports",
       {{"player", nullable_int(row.getColumn(15))},
        {"trainer", nullable_int(row.getColumn(16))},
        {"coach", nullable_int(row.getColumn(17))}}},
  };
  // Assigned, not listed above: an initializer list would copy the config.
  item["config"] = std::move(config);
  return item;
}

constexpr const char* kRobotColumns =
    "side, unum, team, goalie, state, pid, restarts, killed_by_request, exit_code, exit_signal, "
    "exit_cycle, last_cycle, task, stamina";

json robot_row(SQLite::Statement& row) {
  const auto side = row.getColumn(0).getString();
  const int unum = row.getColumn(1).getInt();
  json exit = nullptr;
  if (!row.getColumn(8).isNull() || !row.getColumn(9).isNull() || !row.getColumn(10).isNull()) {
    exit = json{{"code", nullable_int(row.getColumn(8))},
                {"signal", nullable_int(row.getColumn(9))},
                {"cycle", nullable_int(row.getColumn(10))}};
  }
  return json{
      {"id", side + "-" + std::to_string(unum)},
      {"side", side},
      {"unum", unum},
      {"team", row.getColumn(2).getString()},
      {"goalie", row.getColumn(3).getInt() != 0},
      {"state", row.getColumn(4).getString()},
      {"pid", nullable_int(row.getColumn(5))},
      {"restarts", row.getColumn(6).getInt()},
      {"killed_by_request", row.getColumn(7).getInt() != 0},
      {"exit", std::move(exit)},
      {"last_cycle", row.getColumn(11).getInt()},
      {"task", nullable_int(row.getColumn(12))},
      {"stamina", row.getColumn(13).isNull() ? json(nullptr) : json(row.getColumn(13).getDouble())},
  };
}

constexpr const char* kTaskColumns =
    "id, side, kind, params, priority, deadline_cycles, robots_needed, robot, status, assignees, "
    "created_cycle, awarded_cycle, ended_cycle, reassignments, end_reason";

json task_row(SQLite::Statement& row, std::int64_t match) {
  const auto status = row.getColumn(8).getString();
  const auto known = parse_task_status(status);
  return json{
      {"id", row.getColumn(0).getInt()},
      {"match", match},
      {"side", row.getColumn(1).getString()},
      {"kind", row.getColumn(2).getString()},
      {"params", json_text(row.getColumn(3))},
      {"priority", row.getColumn(4).getInt()},
      {"deadline_cycles", row.getColumn(5).getInt()},
      {"robots_needed", row.getColumn(6).getInt()},
      {"robot", nullable_text(row.getColumn(7))},
      {"status", status},
      {"final", !known || is_final(*known)},
      {"end_reason", nullable_text(row.getColumn(14))},
      {"assignees", json_text(row.getColumn(9))},
      {"created_cycle", row.getColumn(10).getInt()},
      {"awarded_cycle", nullable_int(row.getColumn(11))},
      {"ended_cycle", nullable_int(row.getColumn(12))},
      {"reassignments", row.getColumn(13).getInt()},
      {"events", json::array()},
  };
}

void add_task_events(Database& db, std::int64_t match, json& task) {
  auto& events = db.statement(
      "SELECT cycle, side, unum, from_state, to_state, assignees, reassigned, reason, applied "
      "FROM task_events WHERE match_id = ? AND task = ? ORDER BY cycle, id");
  events.bind(1, match);
  events.bind(2, task["id"].get<int>());
  auto& list = task["events"];
  while (events.executeStep()) {
    list.push_back(json{{"cycle", events.getColumn(0).getInt()},
                        {"robot", robot_name(events.getColumn(1), events.getColumn(2))},
                        {"from", nullable_text(events.getColumn(3))},
                        {"to", events.getColumn(4).getString()},
                        {"assignees", json_text(events.getColumn(5))},
                        {"reassigned", events.getColumn(6).getInt() != 0},
                        {"reason", events.getColumn(7).getString()},
                        {"applied", events.getColumn(8).getInt() != 0}});
  }
}

bool match_exists(Database& db, std::int64_t match) {
  auto& query = db.statement("SELECT 1 FROM matches WHERE id = ?");
  query.bind(1, match);
  return query.executeStep();
}

// One read transaction, so the statements of a query see one snapshot; on
// the way out the statements are reset first, so none keeps it open.
class ReadSnapshot {
 public:
  explicit ReadSnapshot(Database& db) : db_(db) { db_.sqlite().exec("BEGIN"); }
  ReadSnapshot(const ReadSnapshot&) = delete;
  ReadSnapshot& operator=(const ReadSnapshot&) = delete;
  ~ReadSnapshot() {
    db_.reset_statements();
    try {
      db_.sqlite().exec("COMMIT");
    } catch (const SQLite::Exception&) {
      // A read transaction holds no changes; failing to end it only means
      // SQLite already ended it.
    }
  }

 private:
  Database& db_;
};

// One history table: its name, the SELECT list after "cycle, side, unum",
// the column a kind filter applies to (empty: none), and how a row becomes
// an item.
struct HistoryTable {
  const char* table;
  const char* columns;
  const char* kind_column;
  std::vector<std::string> names;
};

const HistoryTable& history_table(HistoryKind kind) {
  static const HistoryTable kEvents{"events", "kind, data", "kind",
                                    {"cycle", "robot", "kind", "data"}};
  static const HistoryTable kUtilities{"utilities", "what, target, utility, wire", "what",
                                       {"cycle", "robot", "what", "target", "utility", "wire"}};
  static const HistoryTable kBids{"bids", "task, bidder, utility, own", "",
                                  {"cycle", "robot", "task", "bidder", "utility", "own"}};
  static const HistoryTable kAwards{"awards", "task, assignees, reassigned, self", "",
                                    {"cycle", "robot", "task", "assignees", "reassigned", "self"}};
  static const HistoryTable kMessages{
      "messages", "direction, layer, kind, text, from_unum", "kind",
      {"cycle", "robot", "direction", "layer", "kind", "text", "from"}};
  switch (kind) {
    case HistoryKind::Events: return kEvents;
    case HistoryKind::Utilities: return kUtilities;
    case HistoryKind::Bids: return kBids;
    case HistoryKind::Awards: return kAwards;
    case HistoryKind::Messages: return kMessages;
  }
  return kEvents;
}

json history_row(HistoryKind kind, SQLite::Statement& row) {
  json item{{"cycle", row.getColumn(0).getInt()},
            {"robot", robot_name(row.getColumn(1), row.getColumn(2))}};
  switch (kind) {
    case HistoryKind::Events:
      item["kind"] = row.getColumn(3).getString();
      item["data"] = json_text(row.getColumn(4));
      break;
    case HistoryKind::Utilities:
      item["what"] = row.getColumn(3).getString();
      item["target"] = row.getColumn(4).getInt();
      item["utility"] = row.getColumn(5).getDouble();
      item["wire"] = row.getColumn(6).getInt();
      break;
    case HistoryKind::Bids:
      item["task"] = row.getColumn(3).getInt();
      item["bidder"] = row.getColumn(4).getInt();
      item["utility"] = row.getColumn(5).getDouble();
      item["own"] = row.getColumn(6).getInt() != 0;
      break;
    case HistoryKind::Awards:
      item["task"] = row.getColumn(3).getInt();
      item["assignees"] = json_text(row.getColumn(4));
      item["reassigned"] = row.getColumn(5).getInt() != 0;
      item["self"] = row.getColumn(6).getInt() != 0;
      break;
    case HistoryKind::Messages:
      item["direction"] = row.getColumn(3).getString();
      item["layer"] = nullable_text(row.getColumn(4));
      item["kind"] = row.getColumn(5).getString();
      item["text"] = row.getColumn(6).getString();
      item["from"] = nullable_int(row.getColumn(7));
      break;
  }
  return item;
}

}  // namespace

// Returns a pooled connection to its Queries when the call ends.
class Queries::Lease {
 public:
  Lease(Queries& owner, std::unique_ptr<Database> db) : owner_(owner), db_(std::move(db)) {}
  Lease(const Lease&) = delete;
  Lease& operator=(const Lease&) = delete;
  ~Lease() {
    db_->reset_statements();
    owner_.release(std::move(db_));
  }
  Database& operator*() { return *db_; }

 private:
  Queries& owner_;
  std::unique_ptr<Database> db_;
};

template <class T, class Body>
Result<T> Queries::with_connection(Body&& body) {
  auto leased = acquire();
  if (!leased) return tl::unexpected(leased.error());
  Lease lease(*this, std::move(*leased));
  try {
    return body(*lease);
  } catch (const std::exception& e) {
    return tl::unexpected(internal(e));
  }
}

template <class T, class Body>
Result<T> Queries::with_match(std::int64_t match, Body&& body) {
  return with_connection<T>([&](Database& db) -> Result<T> {
    ReadSnapshot snapshot(db);
    if (!match_exists(db, match)) return tl::unexpected(match_not_found(match));
    return body(db);
  });
}

json Queries::config_of(std::int64_t id, const char* text) {
  {
    std::lock_guard lock(configs_mutex_);
    if (const auto found = configs_.find(id); found != configs_.end()) return found->second;
  }
  json config = json::parse(text, nullptr, false);
  std::lock_guard lock(configs_mutex_);
  if (configs_.size() >= kConfigCacheSize) configs_.clear();
  configs_.emplace(id, config);
  return config;
}

Result<std::unique_ptr<Queries>> Queries::open(const std::string& uri) {
  auto queries = std::make_unique<Queries>(uri);
  auto db = queries->acquire();
  if (!db) return tl::unexpected(db.error());
  queries->release(std::move(*db));
  return queries;
}

Queries::Queries(std::string uri) : uri_(std::move(uri)) {}

Result<std::unique_ptr<Database>> Queries::acquire() {
  {
    std::lock_guard lock(mutex_);
    if (!idle_.empty()) {
      auto db = std::move(idle_.back());
      idle_.pop_back();
      return db;
    }
  }
  auto db = Database::open(uri_, Database::Mode::Read);
  if (!db) return tl::unexpected(db.error());
  return std::make_unique<Database>(std::move(*db));
}

void Queries::release(std::unique_ptr<Database> db) {
  if (!db) return;
  std::lock_guard lock(mutex_);
  idle_.push_back(std::move(db));
}

Result<nlohmann::json> Queries::list_matches(const MatchFilter& filter, Page page) {
  return with_connection<nlohmann::json>([&](Database& db) -> Result<nlohmann::json> {
    // Read both statements from one snapshot, so total matches the page.
    ReadSnapshot snapshot(db);
    const std::string where =
        " WHERE (:status IS NULL OR status = :status) "
        "AND (:team IS NULL OR left_name = :team OR right_name = :team) "
        "AND (:arch IS NULL OR left_architecture = :arch OR right_architecture = :arch)";
    auto bind = [&](SQLite::Statement& statement) {
      if (filter.status) statement.bind(":status", *filter.status);
      if (filter.team) statement.bind(":team", *filter.team);
      if (filter.architecture) statement.bind(":arch", *filter.architecture);
    };
    auto& count = db.statement("SELECT COUNT(*) FROM matches" + where);
    bind(count);
    count.executeStep();
    const std::int64_t total = count.getColumn(0).getInt64();
    auto& rows = db.statement(fmt::format("SELECT {} FROM matches{} ORDER BY id DESC "
                                          "LIMIT :limit OFFSET :offset",
                                          kMatchColumns, where));
    bind(rows);
    rows.bind(":limit", page.limit);
    rows.bind(":offset", page.offset);
    json items = json::array();
    while (rows.executeStep()) {
      const auto id = rows.getColumn(0).getInt64();
      items.push_back(match_row(rows, config_of(id, rows.getColumn(5).getText())));
    }
    return page_of(std::move(items), total, page);
  });
}

Result<nlohmann::json> Queries::match(std::int64_t id) {
  return with_connection<nlohmann::json>([&](Database& db) -> Result<nlohmann::json> {
    auto& row = db.statement(fmt::format("SELECT {} FROM matches WHERE id = ?", kMatchColumns));
    row.bind(1, id);
    if (!row.executeStep()) return tl::unexpected(match_not_found(id));
    return match_row(row, config_of(id, row.getColumn(5).getText()));
  });
}

Result<std::int64_t> Queries::matches_running() {
  return with_connection<std::int64_t>([&](Database& db) -> Result<std::int64_t> {
    auto& count =
        db.statement("SELECT COUNT(*) FROM matches WHERE status IN ('starting', 'running')");
    count.executeStep();
    return count.getColumn(0).getInt64();
  });
}

Result<nlohmann::json> Queries::robots(std::int64_t match) {
  return with_match<nlohmann::json>(match, [&](Database& db) -> Result<nlohmann::json> {
    auto& rows = db.statement(fmt::format(
        "SELECT {} FROM robots WHERE match_id = ? ORDER BY side = 'right', unum", kRobotColumns));
    rows.bind(1, match);
    json items = json::array();
    while (rows.executeStep()) items.push_back(robot_row(rows));
    return json{{"items", std::move(items)}};
  });
}

Result<nlohmann::json> Queries::robot(std::int64_t match, const std::string& robot) {
  return with_match<nlohmann::json>(match, [&](Database& db) -> Result<nlohmann::json> {
    const auto id = RobotId::parse(robot);
    const StoreError not_found = robot_not_found(match, robot);
    if (!id) return tl::unexpected(not_found);
    auto& row = db.statement(fmt::format(
        "SELECT {} FROM robots WHERE match_id = ? AND side = ? AND unum = ?", kRobotColumns));
    row.bind(1, match);
    row.bind(2, id->side);
    row.bind(3, id->unum);
    if (!row.executeStep()) return tl::unexpected(not_found);
    return robot_row(row);
  });
}

Result<nlohmann::json> Queries::tasks(std::int64_t match, const TaskFilter& filter, Page page) {
  return with_match<nlohmann::json>(match, [&](Database& db) -> Result<nlohmann::json> {
    const std::string where =
        " WHERE match_id = :match AND (:side IS NULL OR side = :side) "
        "AND (:status IS NULL OR status = :status)";
    auto bind = [&](SQLite::Statement& statement) {
      statement.bind(":match", match);
      if (filter.side) statement.bind(":side", *filter.side);
      if (filter.status) statement.bind(":status", *filter.status);
    };
    auto& count = db.statement("SELECT COUNT(*) FROM tasks" + where);
    bind(count);
    count.executeStep();
    const std::int64_t total = count.getColumn(0).getInt64();
    auto& rows = db.statement(fmt::format(
        "SELECT {} FROM tasks{} ORDER BY id LIMIT :limit OFFSET :offset", kTaskColumns, where));
    bind(rows);
    rows.bind(":limit", page.limit);
    rows.bind(":offset", page.offset);
    json items = json::array();
    while (rows.executeStep()) items.push_back(task_row(rows, match));
    for (auto& task : items) add_task_events(db, match, task);
    return page_of(std::move(items), total, page);
  });
}

Result<nlohmann::json> Queries::task(std::int64_t match, int task) {
  return with_match<nlohmann::json>(match, [&](Database& db) -> Result<nlohmann::json> {
    auto& row = db.statement(
        fmt::format("SELECT {} FROM tasks WHERE match_id = ? AND id = ?", kTaskColumns));
    row.bind(1, match);
    row.bind(2, task);
    if (!row.executeStep()) {
      return tl::unexpected(
          StoreError{kTaskNotFound, fmt::format("no task {} in match {}", task, match)});
    }
    json item = task_row(row, match);
    add_task_events(db, match, item);
    return item;
  });
}

std::vector<std::string> Queries::history_columns(HistoryKind kind) {
  return history_table(kind).names;
}

namespace {

// The WHERE clause of a history list and how to bind it: only the filters
// given appear in the SQL, so SQLite can pick the index that fits (by robot,
// by kind, by cycle); each combination is prepared once per connection.
struct HistoryWhere {
  std::string sql;
  std::function<void(SQLite::Statement&)> bind;
};

HistoryWhere history_where(std::int64_t match, HistoryKind kind, const HistoryFilter& filter,
                           const std::optional<RobotId>& robot) {
  const auto& table = history_table(kind);
  std::string where = " WHERE match_id = :match";
  if (robot) where += " AND side = :side AND unum = :unum";
  if (filter.from) where += " AND cycle >= :from";
  if (filter.to) where += " AND cycle <= :to";
  const bool by_kind = filter.kind && *table.kind_column != '\0';
  if (by_kind) where += fmt::format(" AND {} = :kind", table.kind_column);
  const bool by_direction = filter.direction && kind == HistoryKind::Messages;
  if (by_direction) where += " AND direction = :direction";
  auto bind = [match, filter, robot, by_kind, by_direction](SQLite::Statement& statement) {
    statement.bind(":match", match);
    if (robot) {
      statement.bind(":side", robot->side);
      statement.bind(":unum", robot->unum);
    }
    if (filter.from) statement.bind(":from", *filter.from);
    if (filter.to) statement.bind(":to", *filter.to);
    if (by_kind) statement.bind(":kind", *filter.kind);
    if (by_direction) statement.bind(":direction", *filter.direction);
  };
  return {std::move(where), std::move(bind)};
}

}  // namespace

Result<nlohmann::json> Queries::history(std::int64_t match, HistoryKind kind,
                                        const HistoryFilter& filter, Page page) {
  std::optional<RobotId> robot;
  if (filter.robot) {
    robot = RobotId::parse(*filter.robot);
    if (!robot) {
      return tl::unexpected(robot_not_found(match, *filter.robot));
    }
  }
  return with_match<nlohmann::json>(match, [&](Database& db) -> Result<nlohmann::json> {
    const auto& table = history_table(kind);
    const auto where = history_where(match, kind, filter, robot);
    auto& count = db.statement(fmt::format("SELECT COUNT(*) FROM {}{}", table.table, where.sql));
    where.bind(count);
    count.executeStep();
    const std::int64_t total = count.getColumn(0).getInt64();
    auto& rows = db.statement(
        fmt::format("SELECT cycle, side, unum, {} FROM {}{} ORDER BY cycle, id "
                    "LIMIT :limit OFFSET :offset",
                    table.columns, table.table, where.sql));
    where.bind(rows);
    rows.bind(":limit", page.limit);
    rows.bind(":offset", page.offset);
    json items = json::array();
    while (rows.executeStep()) items.push_back(history_row(kind, rows));
    return page_of(std::move(items), total, page);
  });
}

Result<HistoryCsvChunk> Queries::history_csv_chunk(std::int64_t match, HistoryKind kind,
                                                   const HistoryFilter& filter,
                                                   std::optional<HistoryCursor> after,
                                                   std::int64_t offset, int rows) {
  std::optional<RobotId> robot;
  if (filter.robot) {
    robot = RobotId::parse(*filter.robot);
    if (!robot) {
      return tl::unexpected(robot_not_found(match, *filter.robot));
    }
  }
  return with_match<HistoryCsvChunk>(match, [&](Database& db) -> Result<HistoryCsvChunk> {
    const auto& table = history_table(kind);
    const auto where = history_where(match, kind, filter, robot);
    // After a cursor the row value seeks straight to it in the index; the
    // first chunk starts at the list's start (OFFSET walks the index once).
    const std::string seek = after ? " AND (cycle, id) > (:after_cycle, :after_id)" : "";
    auto& select = db.statement(fmt::format(
        "SELECT cycle, side, unum, {}, id FROM {}{}{} ORDER BY cycle, id LIMIT :limit{}",
        table.columns, table.table, where.sql, seek, after ? "" : " OFFSET :offset"));
    where.bind(select);
    if (after) {
      select.bind(":after_cycle", after->cycle);
      select.bind(":after_id", after->id);
    } else {
      select.bind(":offset", offset);
    }
    select.bind(":limit", rows);
    const int id_column = select.getColumnCount() - 1;
    json items = json::array();
    HistoryCsvChunk chunk;
    while (select.executeStep()) {
      items.push_back(history_row(kind, select));
      chunk.last = HistoryCursor{select.getColumn(0).getInt(), select.getColumn(id_column).getInt64()};
    }
    chunk.rows = static_cast<int>(items.size());
    chunk.csv = csv_records(table.names, items);
    return chunk;
  });
}

Result<std::string> Queries::history_csv(std::int64_t match, HistoryKind kind,
                                         const HistoryFilter& filter, Page page) {
  auto list = history(match, kind, filter, page);
  if (!list) return tl::unexpected(list.error());
  return to_csv(history_columns(kind), (*list)["items"]);
}

Result<std::vector<std::int64_t>> Queries::matches_past_retention(std::optional<int> keep_matches,
                                                                  std::optional<int> keep_days,
                                                                  const std::string& now) {
  return with_connection<std::vector<std::int64_t>>(
      [&](Database& db) -> Result<std::vector<std::int64_t>> {
        auto& select = db.statement(
            "SELECT id FROM matches WHERE status NOT IN ('starting', 'running') AND ("
            "(:keep IS NOT NULL AND id NOT IN (SELECT id FROM matches WHERE status NOT IN "
            "('starting', 'running') ORDER BY id DESC LIMIT :keep)) OR "
            "(:days IS NOT NULL AND julianday(COALESCE(ended_at, created_at)) < "
            "julianday(:now) - :days)) ORDER BY id");
        if (keep_matches) select.bind(":keep", *keep_matches);
        if (keep_days) select.bind(":days", *keep_days);
        select.bind(":now", now);
        std::vector<std::int64_t> ids;
        while (select.executeStep()) ids.push_back(select.getColumn(0).getInt64());
        return ids;
      });
}

Result<nlohmann::json> Queries::message_counts(std::int64_t match, int from, int to) {
  return with_match<nlohmann::json>(match, [&](Database& db) -> Result<nlohmann::json> {
    auto& rows = db.statement(
        "SELECT cycle, side, unum, direction, layer, text, from_unum FROM messages "
        "WHERE match_id = ? AND cycle BETWEEN ? AND ? ORDER BY cycle, id");
    rows.bind(1, match);
    rows.bind(2, std::max(0, from - MessageTally::kHeardWindowCycles));
    rows.bind(3, to);
    MessageTally tally;
    while (rows.executeStep()) {
      const int cycle = rows.getColumn(0).getInt();
      const auto side = rows.getColumn(1).getString();
      const auto direction = rows.getColumn(3).getString();
      const auto text = rows.getColumn(5).getString();
      if (direction == "sent") {
        const int unum = rows.getColumn(2).getInt();
        const auto layer = rows.getColumn(4).getString();
        if (cycle < from) {
          tally.recall(match, side, unum, cycle, text, layer);
        } else {
          tally.said(match, side, unum, cycle, text, layer);
        }
      } else if (cycle < from) {
        continue;
      } else if (direction == "blocked") {
        tally.blocked(match, side, rows.getColumn(4).getString());
      } else {
        tally.heard(match, side, rows.getColumn(6).getInt(), cycle, text);
      }
    }
    std::map<std::tuple<std::string, std::string, std::string>, std::int64_t> counted;
    for (const auto& [key, delta] : tally.take()) {
      counted[{std::get<1>(key), std::get<2>(key), std::get<3>(key)}] += delta;
    }
    json messages{{"left", json::object()}, {"right", json::object()}};
    for (const auto& [key, count] : counted) {
      if (count == 0) continue;
      const auto& [side, layer, direction] = key;
      auto& counts = messages[side][layer];
      if (counts.is_null()) counts = json{{"sent", 0}, {"heard", 0}, {"blocked", 0}};
      counts[direction] = count;
    }
    return json{{"match", match}, {"from", from}, {"to", to}, {"messages", std::move(messages)}};
  });
}

namespace {

// The fields of a series item that name its bin: the bin and its first
// and last cycle.
json series_bin(std::int64_t bin, int width) {
  return json{{"bin", bin}, {"cycle_from", bin * width}, {"cycle_to", (bin + 1) * width - 1}};
}

}  // namespace

Result<nlohmann::json> Queries::message_series(std::int64_t match, int width,
                                               const std::string& direction) {
  return with_match<nlohmann::json>(match, [&](Database& db) -> Result<nlohmann::json> {
    auto& rows = db.statement(
        "SELECT cycle / :width AS bin, side, COALESCE(layer, 'none') AS layer_name, COUNT(*) "
        "FROM messages WHERE match_id = :match AND direction = :direction "
        "GROUP BY bin, side, layer_name ORDER BY bin, side, layer_name");
    rows.bind(":width", width);
    rows.bind(":match", match);
    rows.bind(":direction", direction);
    json items = json::array();
    while (rows.executeStep()) {
      json item = series_bin(rows.getColumn(0).getInt64(), width);
      item["side"] = rows.getColumn(1).getString();
      item["layer"] = rows.getColumn(2).getString();
      item["count"] = rows.getColumn(3).getInt64();
      items.push_back(std::move(item));
    }
    return json{{"match", match}, {"width", width}, {"direction", direction},
                {"items", std::move(items)}};
  });
}

Result<nlohmann::json> Queries::utility_series(std::int64_t match, int width) {
  return with_match<nlohmann::json>(match, [&](Database& db) -> Result<nlohmann::json> {
    auto& rows = db.statement(
        "SELECT cycle / :width AS bin, side, unum, MAX(utility) FROM utilities "
        "WHERE match_id = :match GROUP BY bin, side, unum ORDER BY bin, side, unum");
    rows.bind(":width", width);
    rows.bind(":match", match);
    json items = json::array();
    while (rows.executeStep()) {
      json item = series_bin(rows.getColumn(0).getInt64(), width);
      item["robot"] = robot_name(rows.getColumn(1), rows.getColumn(2));
      item["best"] = rows.getColumn(3).getDouble();
      items.push_back(std::move(item));
    }
    return json{{"match", match}, {"width", width}, {"items", std::move(items)}};
  });
}

Result<nlohmann::json> Queries::summary(std::int64_t match) {
  return with_connection<nlohmann::json>([&](Database& db) -> Result<nlohmann::json> {
    ReadSnapshot snapshot(db);
    auto& head = db.statement(
        "SELECT status, left_score, right_score, cycle, telemetry_dropped FROM matches "
        "WHERE id = ?");
    head.bind(1, match);
    if (!head.executeStep()) return tl::unexpected(match_not_found(match));
    json out{{"match", match},
             {"status", head.getColumn(0).getString()},
             {"score",
              {{"left", head.getColumn(1).getInt()}, {"right", head.getColumn(2).getInt()}}},
             {"cycles", head.getColumn(3).getInt()}};
    const std::int64_t manager_dropped = head.getColumn(4).getInt64();

    // Messages per side and layer, counted at ingest (MessageTally): a
    // heard message under the layer of the team-mate's say it repeats, else
    // under "unknown".
    json messages{{"left", json::object()}, {"right", json::object()}};
    auto& counted = db.statement(
        "SELECT side, layer, direction, count FROM message_counts WHERE match_id = ? "
        "AND count != 0");
    counted.bind(1, match);
    while (counted.executeStep()) {
      auto& counts = messages[counted.getColumn(0).getString()][counted.getColumn(1).getString()];
      if (counts.is_null()) counts = json{{"sent", 0}, {"heard", 0}, {"blocked", 0}};
      counts[counted.getColumn(2).getString()] = counted.getColumn(3).getInt64();
    }
    out["messages"] = std::move(messages);

    json tasks{{"injected", 0}, {"completed", 0}, {"failed", 0}, {"expired", 0},
               {"cancelled", 0}};
    auto& statuses = db.statement(
        "SELECT status, COUNT(*) FROM tasks WHERE match_id = ? GROUP BY status");
    statuses.bind(1, match);
    std::int64_t injected = 0;
    while (statuses.executeStep()) {
      const auto status = statuses.getColumn(0).getString();
      const auto n = statuses.getColumn(1).getInt64();
      injected += n;
      if (tasks.contains(status)) tasks[status] = n;
    }
    tasks["injected"] = injected;
    out["tasks"] = std::move(tasks);

    // Kills: the tasks the robot held (recorded with the kill) and the first
    // award of one of them to other robots at or after the kill cycle.
    json kills = json::array();
    auto& killed = db.statement(
        "SELECT cycle, side, unum, data FROM events WHERE match_id = ? AND kind = 'robot_killed' "
        "ORDER BY cycle, id");
    killed.bind(1, match);
    struct Kill {
      int cycle;
      std::string side;
      int unum;
      json tasks;
    };
    std::vector<Kill> found;
    while (killed.executeStep()) {
      if (killed.getColumn(1).isNull()) continue;
      json data = json_text(killed.getColumn(3));
      json held = data.is_object() && data.contains("tasks") && data["tasks"].is_array()
                      ? data["tasks"]
                      : json::array();
      found.push_back({killed.getColumn(0).getInt(), killed.getColumn(1).getString(),
                       killed.getColumn(2).getInt(), std::move(held)});
    }
    for (const auto& kill : found) {
      json after = nullptr;
      for (const auto& task : kill.tasks) {
        if (!task.is_number_integer()) continue;
        auto& award = db.statement(
            "SELECT MIN(cycle) FROM ("
            "SELECT cycle FROM awards a WHERE a.match_id = :match AND a.side = :side "
            "AND a.task = :task AND a.cycle >= :cycle AND a.unum != :unum "
            "AND NOT EXISTS (SELECT 1 FROM json_each(a.assignees) WHERE value = :unum) "
            "UNION ALL "
            "SELECT cycle FROM task_events e WHERE e.match_id = :match AND e.side = :side "
            "AND e.task = :task AND e.to_state = 'awarded' AND e.cycle >= :cycle "
            "AND e.unum IS NOT :unum "
            "AND NOT EXISTS (SELECT 1 FROM json_each(e.assignees) WHERE value = :unum))");
        award.bind(":match", match);
        award.bind(":side", kill.side);
        award.bind(":task", task.get<int>());
        award.bind(":cycle", kill.cycle);
        award.bind(":unum", kill.unum);
        if (award.executeStep() && !award.getColumn(0).isNull()) {
          const int cycles = award.getColumn(0).getInt() - kill.cycle;
          if (after.is_null() || cycles < after.get<int>()) after = cycles;
        }
      }
      kills.push_back(json{{"robot", kill.side + "-" + std::to_string(kill.unum)},
                           {"cycle", kill.cycle},
                           {"tasks", kill.tasks},
                           {"reawarded_after_cycles", after}});
    }
    out["kills"] = std::move(kills);
    out["agreement"] = stored_task_agreement(db, match, out["cycles"].get<int>());

    auto& stored = db.statement(
        "SELECT COALESCE(SUM(lines_received), 0) FROM robots WHERE match_id = ?");
    stored.bind(1, match);
    stored.executeStep();
    auto& agent_dropped = db.statement(
        "SELECT COALESCE(SUM(agent_dropped), 0) FROM robot_runs WHERE match_id = ?");
    agent_dropped.bind(1, match);
    agent_dropped.executeStep();
    out["telemetry"] = json{
        {"stored", stored.getColumn(0).getInt64()},
        {"dropped", manager_dropped + agent_dropped.getColumn(0).getInt64()}};
    return out;
  });
}

}  // namespace hamr::server::store
