#include "server/store/recorder.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <limits>
#include <optional>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

#include <fmt/chrono.h>
#include <fmt/format.h>
#include <SQLiteCpp/Statement.h>
#include <SQLiteCpp/VariadicBind.h>

#include "server/store/task_lifecycle.hpp"

namespace hamr::server::store {

namespace {

using nlohmann::json;

constexpr std::size_t kBadLineKeep = 512;
constexpr int kLeftFirstTask = 1;
constexpr int kLeftLastTask = 49;
constexpr int kRightFirstTask = 51;
constexpr int kRightLastTask = 99;

std::string now_utc() {
  const auto now = std::chrono::floor<std::chrono::seconds>(std::chrono::system_clock::now());
  return fmt::format("{:%Y-%m-%dT%H:%M:%SZ}", now);
}

std::string stamp(const std::string& value) { return value == "now" ? now_utc() : value; }

// Binds the value, or NULL when unset; `key` is a 1-based index or a ":name".
template <class Key, class T>
void bind_optional(SQLite::Statement& statement, Key key, const std::optional<T>& value) {
  if (value) {
    statement.bind(key, *value);
  } else {
    statement.bind(key);
  }
}

// Runs the cached statement `sql` with `values` bound to its parameters in
// order (none may be optional; bind those by hand).
template <class... Values>
void execute(Database& db, std::string_view sql, const Values&... values) {
  auto& statement = db.statement(sql);
  SQLite::bind(statement, values...);
  statement.exec();
}

// A telemetry line whose fields have the wrong shape; what() is the reason
// stored with the bad line.
struct BadField : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A task's stored status and the cycle it last changed at.
struct StoredTask {
  std::string side;
  TaskStatus status = TaskStatus::Queued;
  int status_cycle = 0;
  std::string assignees;
};

// The task (match, id), or nullopt when there is none. A status the
// lifecycle does not know (only a database edited by hand) reads as final,
// so nothing moves it.
std::optional<StoredTask> find_task(Database& db, std::int64_t match, int task) {
  auto& find = db.statement(
      "SELECT side, status, status_cycle, assignees FROM tasks WHERE match_id = ? AND id = ?");
  find.bind(1, match);
  find.bind(2, task);
  if (!find.executeStep()) return std::nullopt;
  StoredTask stored{find.getColumn(0).getString(),
                    parse_task_status(find.getColumn(1).getString()).value_or(TaskStatus::Expired),
                    find.getColumn(2).getInt(), find.getColumn(3).getString()};
  find.reset();
  return stored;
}

// A change the manager itself makes (robot NULL): a task_events row and the
// task's final status `to` with its reason, at `cycle` (or the status cycle
// when later), no assignees.
void end_task(Database& db, std::int64_t match, int task, const StoredTask& stored,
              TaskStatus to, int cycle, std::string_view reason) {
  const int at = std::max(cycle, stored.status_cycle);
  auto& event = db.statement(
      "INSERT INTO task_events (match_id, task, side, unum, cycle, from_state, to_state, "
      "assignees, reassigned, reason, applied) VALUES (?, ?, ?, NULL, ?, ?, ?, ?, 0, ?, 1)");
  event.bind(1, match);
  event.bind(2, task);
  event.bind(3, stored.side);
  event.bind(4, at);
  event.bind(5, std::string(to_string(stored.status)));
  event.bind(6, std::string(to_string(to)));
  event.bind(7, stored.assignees);
  event.bind(8, std::string(reason));
  event.exec();
  auto& update = db.statement(
      "UPDATE tasks SET status = ?, status_cycle = ?, ended_cycle = ?, end_reason = ?, "
      "assignees = '[]' WHERE match_id = ? AND id = ?");
  update.bind(1, std::string(to_string(to)));
  update.bind(2, at);
  update.bind(3, at);
  update.bind(4, std::string(reason));
  update.bind(5, match);
  update.bind(6, task);
  update.exec();
}

using Field = TelemetryFields::Field;
using FieldType = TelemetryFields::Type;

const char* type_name(FieldType type) {
  switch (type) {
    case FieldType::Null: return "null";
    case FieldType::Boolean: return "a boolean";
    case FieldType::Integer:
    case FieldType::Unsigned:
    case FieldType::Real: return "a number";
    case FieldType::String: return "a string";
    case FieldType::IntegerArray:
    case FieldType::Array: return "an array";
    case FieldType::Object: return "an object";
  }
  return "unknown";
}

[[noreturn]] void wrong_type(std::string_view key, const char* wanted, const Field& field) {
  throw BadField(fmt::format("field '{}' must be {}, not {}", key, wanted, type_name(field.type)));
}

const Field& required(const TelemetryFields& fields, std::string_view key) {
  if (const Field* field = fields.find(key)) return *field;
  throw BadField(fmt::format("field '{}' is missing", key));
}

// A number field as T. Like nlohmann's get<T>(), any JSON number (and a
// boolean) converts; a real outside T's range is refused.
template <class T>
T number_field(const TelemetryFields& fields, std::string_view key) {
  const Field& field = required(fields, key);
  switch (field.type) {
    case FieldType::Integer: return static_cast<T>(field.integer);
    case FieldType::Unsigned: return static_cast<T>(field.unsigned_value);
    case FieldType::Boolean: return static_cast<T>(field.boolean);
    case FieldType::Real:
      if constexpr (std::is_integral_v<T>) {
        // Both bounds are exact doubles for int and int64.
        constexpr double kLow = static_cast<double>(std::numeric_limits<T>::min());
        constexpr double kHigh = -kLow;
        if (!(field.real >= kLow && field.real < kHigh)) {
          throw BadField(fmt::format("field '{}' is out of range", key));
        }
      }
      return static_cast<T>(field.real);
    default: wrong_type(key, "a number", field);
  }
}

int int_field(const TelemetryFields& fields, std::string_view key) {
  return number_field<int>(fields, key);
}
double real_field(const TelemetryFields& fields, std::string_view key) {
  return number_field<double>(fields, key);
}
bool bool_field(const TelemetryFields& fields, std::string_view key) {
  const Field& field = required(fields, key);
  if (field.type != FieldType::Boolean) wrong_type(key, "a boolean", field);
  return field.boolean;
}
std::string_view text_field(const TelemetryFields& fields, std::string_view key) {
  const Field& field = required(fields, key);
  if (field.type != FieldType::String) wrong_type(key, "a string", field);
  return field.text;
}

// assignees must be an array of integers; returned as its compact JSON text.
std::string_view assignees_field(const TelemetryFields& fields) {
  const Field& field = required(fields, "assignees");
  if (field.type == FieldType::IntegerArray) return field.text;
  if (field.type == FieldType::Array) throw BadField("assignees must hold integers");
  throw BadField("assignees must be an array");
}

// The fields of a telemetry line that are not the common stamp, as the
// event's data. Only the rarer kinds go to events, so a DOM is fine here.
json payload(std::string_view line) {
  json data = json::parse(line);
  for (const char* stamp : {"cycle", "event", "robot", "team"}) data.erase(stamp);
  return data;
}

}  // namespace

Recorder::Recorder(Database& db)
    : db_(db),
      message_rows_("messages", {"match_id", "cycle", "side", "unum", "direction", "layer", "kind",
                                 "text", "from_unum"}),
      utility_rows_("utilities",
                    {"match_id", "cycle", "side", "unum", "what", "target", "utility", "wire"}),
      bid_rows_("bids", {"match_id", "cycle", "side", "unum", "task", "bidder", "utility", "own"}),
      award_rows_("awards", {"match_id", "cycle", "side", "unum", "task", "assignees",
                             "reassigned", "self"}),
      cycle_stats_rows_("cycle_stats", {"match_id", "side", "unum", "cycle", "decision_us"}),
      event_rows_("events", {"match_id", "cycle", "side", "unum", "kind", "data"}) {}

bool Recorder::match_exists(std::int64_t match) {
  auto& query = db_.statement("SELECT 1 FROM matches WHERE id = ?");
  query.bind(1, match);
  return query.executeStep();
}

bool Recorder::robot_exists(const RobotKey& key) {
  if (known_robots_.contains(key)) return true;
  auto& query = db_.statement("SELECT 1 FROM robots WHERE match_id = ? AND side = ? AND unum = ?");
  query.bind(1, std::get<0>(key));
  query.bind(2, std::get<1>(key));
  query.bind(3, std::get<2>(key));
  if (!query.executeStep()) return false;
  known_robots_.insert(key);
  return true;
}

Result<std::int64_t> Recorder::create_match(const NewMatch& match) {
  try {
    write_rows();
    auto& insert = db_.statement(
        "INSERT INTO matches (status, created_at, config, seed, left_name, left_architecture, "
        "right_name, right_architecture, player_port, trainer_port, coach_port) "
        "VALUES ('starting', ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    insert.bind(1, match.created_at.empty() ? now_utc() : match.created_at);
    insert.bind(2, match.config.dump());
    insert.bind(3, match.seed);
    insert.bind(4, match.left_name);
    insert.bind(5, match.left_architecture);
    insert.bind(6, match.right_name);
    insert.bind(7, match.right_architecture);
    insert.bind(8, match.player_port);
    insert.bind(9, match.trainer_port);
    insert.bind(10, match.coach_port);
    insert.exec();
    return db_.sqlite().getLastInsertRowid();
  } catch (const std::exception& e) {
    return tl::unexpected(storage_failed(e));
  }
}

Result<void> Recorder::update_match(std::int64_t match, const MatchUpdate& update) {
  try {
    write_rows();
    auto& statement = db_.statement(
        "UPDATE matches SET status = COALESCE(:status, status), "
        "started_at = COALESCE(:started_at, started_at), "
        "ended_at = COALESCE(:ended_at, ended_at), "
        "left_score = COALESCE(:left_score, left_score), "
        "right_score = COALESCE(:right_score, right_score), "
        "cycle = COALESCE(:cycle, cycle), play_mode = COALESCE(:play_mode, play_mode), "
        "error = COALESCE(:error, error), "
        "player_port = COALESCE(:player_port, player_port), "
        "trainer_port = COALESCE(:trainer_port, trainer_port), "
        "coach_port = COALESCE(:coach_port, coach_port) WHERE id = :id");
    bind_optional(statement, ":status", update.status);
    bind_optional(statement, ":started_at",
                  update.started_at ? std::optional(stamp(*update.started_at)) : std::nullopt);
    bind_optional(statement, ":ended_at",
                  update.ended_at ? std::optional(stamp(*update.ended_at)) : std::nullopt);
    bind_optional(statement, ":left_score", update.left_score);
    bind_optional(statement, ":right_score", update.right_score);
    bind_optional(statement, ":cycle", update.cycle);
    bind_optional(statement, ":play_mode", update.play_mode);
    bind_optional(statement, ":error", update.error);
    bind_optional(statement, ":player_port", update.player_port);
    bind_optional(statement, ":trainer_port", update.trainer_port);
    bind_optional(statement, ":coach_port", update.coach_port);
    statement.bind(":id", match);
    if (statement.exec() == 0) {
      return tl::unexpected(match_not_found(match));
    }
    if (update.status && *update.status != "starting" && *update.status != "running") {
      messages_.forget(match);
    }
    return {};
  } catch (const std::exception& e) {
    return tl::unexpected(storage_failed(e));
  }
}

Result<int> Recorder::close_unstarted_robots(std::int64_t match) {
  try {
    write_rows();
    auto& statement = db_.statement(
        "UPDATE robots SET state = 'exited', pid = NULL "
        "WHERE match_id = ? AND state = 'starting'");
    statement.bind(1, match);
    return statement.exec();
  } catch (const std::exception& e) {
    return tl::unexpected(storage_failed(e));
  }
}

Result<void> Recorder::add_robot(std::int64_t match, const NewRobot& robot) {
  try {
    write_rows();
    if (!match_exists(match)) {
      return tl::unexpected(match_not_found(match));
    }
    auto& upsert = db_.statement(
        "INSERT INTO robots (match_id, side, unum, team, goalie) VALUES (?, ?, ?, ?, ?) "
        "ON CONFLICT (match_id, side, unum) DO UPDATE SET team = excluded.team, "
        "goalie = excluded.goalie");
    upsert.bind(1, match);
    upsert.bind(2, robot.id.side);
    upsert.bind(3, robot.id.unum);
    upsert.bind(4, robot.team);
    upsert.bind(5, robot.goalie ? 1 : 0);
    upsert.exec();
    known_robots_.insert({match, robot.id.side, robot.id.unum});
    return {};
  } catch (const std::exception& e) {
    return tl::unexpected(storage_failed(e));
  }
}

Result<void> Recorder::robot_started(std::int64_t match, const RobotId& robot, int pid,
                                     int cycle) {
  try {
    write_rows();
    if (!robot_exists({match, robot.side, robot.unum})) {
      return tl::unexpected(robot_not_found(match, robot.str()));
    }
    auto& runs = db_.statement(
        "SELECT COUNT(*) FROM robot_runs WHERE match_id = ? AND side = ? AND unum = ?");
    runs.bind(1, match);
    runs.bind(2, robot.side);
    runs.bind(3, robot.unum);
    runs.executeStep();
    const bool restart = runs.getColumn(0).getInt64() > 0;

    auto& update = db_.statement(
        "UPDATE robots SET state = 'running', pid = ?, exit_code = NULL, exit_signal = NULL, "
        "exit_cycle = NULL, killed_by_request = 0, restarts = restarts + ? "
        "WHERE match_id = ? AND side = ? AND unum = ?");
    update.bind(1, pid);
    update.bind(2, restart ? 1 : 0);
    update.bind(3, match);
    update.bind(4, robot.side);
    update.bind(5, robot.unum);
    update.exec();

    auto& run = db_.statement(
        "INSERT INTO robot_runs (match_id, side, unum, pid, started_at, started_cycle) "
        "VALUES (?, ?, ?, ?, ?, ?)");
    run.bind(1, match);
    run.bind(2, robot.side);
    run.bind(3, robot.unum);
    run.bind(4, pid);
    run.bind(5, now_utc());
    run.bind(6, cycle);
    run.exec();

    store_event(match, robot, restart ? "robot_restarted" : "robot_started", cycle,
                json{{"pid", pid}});
    return {};
  } catch (const std::exception& e) {
    return tl::unexpected(storage_failed(e));
  }
}

Result<void> Recorder::robot_exited(std::int64_t match, const RobotId& robot,
                                    const ProcessExit& exit) {
  try {
    write_rows();
    if (!robot_exists({match, robot.side, robot.unum})) {
      return tl::unexpected(robot_not_found(match, robot.str()));
    }
    auto& update = db_.statement(
        "UPDATE robots SET state = :state, pid = NULL, exit_code = :code, exit_signal = :signal, "
        "exit_cycle = :cycle, killed_by_request = :killed "
        "WHERE match_id = :match AND side = :side AND unum = :unum");
    update.bind(":state", exit.killed_by_request ? "killed" : "exited");
    bind_optional(update, ":code", exit.code);
    bind_optional(update, ":signal", exit.signal);
    update.bind(":cycle", exit.cycle);
    update.bind(":killed", exit.killed_by_request ? 1 : 0);
    update.bind(":match", match);
    update.bind(":side", robot.side);
    update.bind(":unum", robot.unum);
    update.exec();

    auto& run = db_.statement(
        "UPDATE robot_runs SET ended_at = :now, exit_code = :code, exit_signal = :signal, "
        "exit_cycle = :cycle, killed_by_request = :killed WHERE id = "
        "(SELECT MAX(id) FROM robot_runs WHERE match_id = :match AND side = :side "
        "AND unum = :unum) AND ended_at IS NULL");
    run.bind(":now", now_utc());
    bind_optional(run, ":code", exit.code);
    bind_optional(run, ":signal", exit.signal);
    run.bind(":cycle", exit.cycle);
    run.bind(":killed", exit.killed_by_request ? 1 : 0);
    run.bind(":match", match);
    run.bind(":side", robot.side);
    run.bind(":unum", robot.unum);
    run.exec();

    json data{{"code", exit.code ? json(*exit.code) : json(nullptr)},
              {"signal", exit.signal ? json(*exit.signal) : json(nullptr)}};
    if (exit.killed_by_request) {
      // The tasks the robot held when it died, for the summary's time to
      // re-award: those the team's latest task_state at or before the kill's
      // cycle gives it, those its own latest report of each task gave it
      // (team-mates' views of an award can differ for a few cycles), and the
      // task its last cycle_stats named. Not the tasks table's status: the
      // exit is written when the process is gone, by when team-mates may
      // have reported cycles after the kill — an award to the dead robot
      // from its last bid, as many cycles of them as the timing gave.
      auto& held = db_.statement(
          "SELECT t.id FROM tasks t WHERE t.match_id = :match AND t.side = :side "
          "AND EXISTS (SELECT 1 FROM task_events e WHERE e.id = "
          "(SELECT l.id FROM task_events l WHERE l.match_id = :match AND l.task = t.id "
          "AND l.side = :side AND l.cycle <= :cycle ORDER BY l.cycle DESC, l.id DESC LIMIT 1) "
          "AND e.to_state IN ('awarded', 'underway') "
          "AND EXISTS (SELECT 1 FROM json_each(e.assignees) WHERE value = :unum)) "
          "UNION SELECT e.task FROM task_events e WHERE e.match_id = :match "
          "AND e.side = :side AND e.unum = :unum AND e.to_state IN ('awarded', 'underway') "
          "AND e.id = (SELECT MAX(l.id) FROM task_events l WHERE l.match_id = :match "
          "AND l.task = e.task AND l.side = :side AND l.unum = :unum) "
          "AND EXISTS (SELECT 1 FROM json_each(e.assignees) WHERE value = :unum) "
          "UNION SELECT task FROM robots WHERE match_id = :match AND side = :side "
          "AND unum = :unum AND task IS NOT NULL ORDER BY 1");
      held.bind(":match", match);
      held.bind(":side", robot.side);
      held.bind(":unum", robot.unum);
      held.bind(":cycle", exit.cycle);
      json tasks = json::array();
      while (held.executeStep()) tasks.push_back(held.getColumn(0).getInt());
      data["tasks"] = std::move(tasks);
    }
    store_event(match, robot, exit.killed_by_request ? "robot_killed" : "robot_exited",
                exit.cycle, data);
    return {};
  } catch (const std::exception& e) {
    return tl::unexpected(storage_failed(e));
  }
}

Result<int> Recorder::create_task(std::int64_t match, const NewTask& task) {
  try {
    write_rows();
    if (!match_exists(match)) {
      return tl::unexpected(match_not_found(match));
    }
    if (task.side != "left" && task.side != "right") {
      return tl::unexpected(StoreError{kBadRequest, fmt::format("no side {}", task.side)});
    }
    const bool left = task.side == "left";
    const int first = left ? kLeftFirstTask : kRightFirstTask;
    const int last = left ? kLeftLastTask : kRightLastTask;
    auto& used = db_.statement(
        "SELECT id FROM tasks WHERE match_id = ? AND id BETWEEN ? AND ? ORDER BY id");
    used.bind(1, match);
    used.bind(2, first);
    used.bind(3, last);
    int id = first;
    while (used.executeStep() && used.getColumn(0).getInt() == id) ++id;
    if (id > last) {
      return tl::unexpected(StoreError{
          kTaskLimit, fmt::format("match {} used all {} task ids of the {} side", match,
                                  last - first + 1, task.side)});
    }
    auto& insert = db_.statement(
        "INSERT INTO tasks (match_id, id, side, kind, params, priority, deadline_cycles, "
        "robots_needed, robot, status, status_cycle, created_cycle) "
        "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, 'queued', ?, ?)");
    insert.bind(1, match);
    insert.bind(2, id);
    insert.bind(3, task.side);
    insert.bind(4, task.kind);
    insert.bind(5, task.params.dump());
    insert.bind(6, task.priority);
    insert.bind(7, task.deadline_cycles);
    insert.bind(8, task.robots_needed);
    bind_optional(insert, 9, task.robot);
    insert.bind(10, task.created_cycle);
    insert.bind(11, task.created_cycle);
    insert.exec();
    return id;
  } catch (const std::exception& e) {
    return tl::unexpected(storage_failed(e));
  }
}

Result<void> Recorder::cancel_task(std::int64_t match, int task, int cycle) {
  try {
    write_rows();
    const auto stored = find_task(db_, match, task);
    if (!stored) {
      return tl::unexpected(
          StoreError{kTaskNotFound, fmt::format("no task {} in match {}", task, match)});
    }
    if (!transition_allowed(stored->status, TaskStatus::Cancelled)) {
      return tl::unexpected(StoreError{
          kTaskFinal, fmt::format("task {} of match {} is {}, a final status", task, match,
                                  to_string(stored->status))});
    }
    end_task(db_, match, task, *stored, TaskStatus::Cancelled, cycle, kCancelledByRequest);
    return {};
  } catch (const std::exception& e) {
    return tl::unexpected(storage_failed(e));
  }
}

Result<std::vector<int>> Recorder::expire_open_tasks(std::int64_t match, int cycle,
                                                     const std::string& reason) {
  try {
    write_rows();
    std::vector<int> open;
    auto& find = db_.statement("SELECT id, status FROM tasks WHERE match_id = ? ORDER BY id");
    find.bind(1, match);
    while (find.executeStep()) {
      const auto status = parse_task_status(find.getColumn(1).getString());
      if (status && transition_allowed(*status, TaskStatus::Expired)) {
        open.push_back(find.getColumn(0).getInt());
      }
    }
    find.reset();
    for (const int task : open) {
      end_task(db_, match, task, *find_task(db_, match, task), TaskStatus::Expired, cycle,
               reason);
    }
    return open;
  } catch (const std::exception& e) {
    return tl::unexpected(storage_failed(e));
  }
}

void Recorder::store_event(std::int64_t match, const RobotId& robot, std::string_view kind,
                           int cycle, const json& data) {
  execute(db_,
          "INSERT INTO events (match_id, cycle, side, unum, kind, data) VALUES (?, ?, ?, ?, ?, ?)",
          match, cycle, robot.side, robot.unum, std::string(kind), data.dump());
}

void Recorder::add_telemetry_event(std::int64_t match, const RobotId& robot,
                                   std::string_view kind, int cycle, std::string_view line) {
  event_rows_.add(match, cycle, robot.side, robot.unum, kind, payload(line).dump());
}

Result<void> Recorder::add_event(std::int64_t match, const NewEvent& event) {
  try {
    write_rows();
    if (!match_exists(match)) {
      return tl::unexpected(match_not_found(match));
    }
    if (event.robot) {
      store_event(match, *event.robot, event.kind, event.cycle, event.data);
      return {};
    }
    auto& insert = db_.statement(
        "INSERT INTO events (match_id, cycle, side, unum, kind, data) "
        "VALUES (?, ?, NULL, NULL, ?, ?)");
    insert.bind(1, match);
    insert.bind(2, event.cycle);
    insert.bind(3, event.kind);
    insert.bind(4, event.data.dump());
    insert.exec();
    return {};
  } catch (const std::exception& e) {
    return tl::unexpected(storage_failed(e));
  }
}

Result<void> Recorder::delete_match(std::int64_t match) {
  try {
    // Whatever this batch gathered goes in first: a counter or row of the
    // match written after the delete would break its foreign key.
    if (auto applied = apply_counters(); !applied) {
      return applied;
    }
    auto& status = db_.statement("SELECT status FROM matches WHERE id = ?");
    status.bind(1, match);
    if (!status.executeStep()) {
      status.reset();
      return tl::unexpected(match_not_found(match));
    }
    const std::string current = status.getColumn(0).getString();
    status.reset();
    if (current == "starting" || current == "running") {
      return tl::unexpected(StoreError{
          kMatchRunning, fmt::format("match {} is {}: stop it first", match, current)});
    }
    execute(db_, "DELETE FROM matches WHERE id = ?", match);
    std::erase_if(known_robots_, [match](const RobotKey& key) { return std::get<0>(key) == match; });
    return {};
  } catch (const std::exception& e) {
    return tl::unexpected(storage_failed(e));
  }
}

Result<int> Recorder::mark_interrupted_matches() {
  try {
    write_rows();
    struct Interrupted {
      std::int64_t id;
      std::string status;
      int cycle;
    };
    std::vector<Interrupted> matches;
    // The match row's cycle is written every kCycleUpdate frames; its
    // records (telemetry, robots' last cycles, events) may have gone further.
    auto& find = db_.statement(
        "SELECT m.id, m.status, MAX(m.cycle, "
        "COALESCE((SELECT MAX(last_cycle) FROM robots r WHERE r.match_id = m.id), 0), "
        "COALESCE((SELECT MAX(cycle) FROM events e WHERE e.match_id = m.id), 0), "
        "COALESCE((SELECT MAX(cycle) FROM task_events t WHERE t.match_id = m.id), 0)) "
        "FROM matches m WHERE m.status IN ('starting', 'running') ORDER BY m.id");
    while (find.executeStep()) {
      matches.push_back({find.getColumn(0).getInt64(), find.getColumn(1).getString(),
                         find.getColumn(2).getInt()});
    }
    const std::string now = now_utc();
    for (const auto& match : matches) {
      auto& update = db_.statement(
          "UPDATE matches SET status = 'aborted', ended_at = ?, cycle = ?, "
          "error = COALESCE(error, 'manager restarted') WHERE id = ?");
      update.bind(1, now);
      update.bind(2, match.cycle);
      update.bind(3, match.id);
      update.exec();
      auto& robots = db_.statement(
          "UPDATE robots SET state = 'exited', pid = NULL "
          "WHERE match_id = ? AND state IN ('starting', 'running')");
      robots.bind(1, match.id);
      robots.exec();
      auto& runs = db_.statement(
          "UPDATE robot_runs SET ended_at = ? WHERE match_id = ? AND ended_at IS NULL");
      runs.bind(1, now);
      runs.bind(2, match.id);
      runs.exec();
      auto& event = db_.statement(
          "INSERT INTO events (match_id, cycle, side, unum, kind, data) "
          "VALUES (?, ?, NULL, NULL, 'match_aborted', ?)");
      event.bind(1, match.id);
      event.bind(2, match.cycle);
      event.bind(3, json{{"reason", "manager restarted"}, {"status", match.status}}.dump());
      event.exec();
      auto expired = expire_open_tasks(match.id, match.cycle, match_end_reason("aborted"));
      if (!expired) return tl::unexpected(expired.error());
    }
    return static_cast<int>(matches.size());
  } catch (const std::exception& e) {
    return tl::unexpected(storage_failed(e));
  }
}

void Recorder::store_bad_line(std::int64_t match, const RobotId& robot, std::string_view line,
                              std::string_view reason) {
  auto& counters = counters_[{match, robot.side, robot.unum}];
  ++counters.lines;
  ++counters.bad;
  const json data{{"line", std::string(line.substr(0, kBadLineKeep))}, {"reason", reason}};
  // The line may hold invalid UTF-8 (or be cut inside a character): replace
  // it rather than let dump() throw.
  event_rows_.add(match, counters.last_cycle, robot.side, robot.unum,
                  std::string_view("bad_telemetry"),
                  data.dump(-1, ' ', false, json::error_handler_t::replace));
}

void Recorder::update_run_dropped(std::int64_t match, const RobotId& robot, std::int64_t dropped) {
  execute(db_,
          "UPDATE robot_runs SET agent_dropped = MAX(agent_dropped, ?) WHERE id = "
          "(SELECT MAX(id) FROM robot_runs WHERE match_id = ? AND side = ? AND unum = ?)",
          dropped, match, robot.side, robot.unum);
}

Result<bool> Recorder::ingest(std::int64_t match, std::string_view robot_text,
                              std::string_view line) {
  const auto robot = RobotId::parse(robot_text);
  if (!robot) {
    return tl::unexpected(StoreError{kRobotNotFound, fmt::format("bad robot id {}", robot_text)});
  }
  try {
    const RobotKey key{match, robot->side, robot->unum};
    if (!robot_exists(key)) {
      return tl::unexpected(robot_not_found(match, robot_text));
    }
    switch (fields_.parse(line)) {
      case TelemetryFields::Shape::NotJson:
        store_bad_line(match, *robot, line, "not JSON");
        return false;
      case TelemetryFields::Shape::NotAnObject:
        store_bad_line(match, *robot, line, "not a JSON object");
        return false;
      case TelemetryFields::Shape::Object: break;
    }
    const Field* cycle_field = fields_.find("cycle");
    const Field* kind_field = fields_.find("event");
    if (cycle_field == nullptr || !cycle_field->is_integer() || kind_field == nullptr ||
        kind_field->type != FieldType::String) {
      store_bad_line(match, *robot, line, "no integer cycle or string event");
      return false;
    }
    const int cycle = int_field(fields_, "cycle");
    const std::string_view kind = kind_field->text;
    try {
      store_telemetry(match, *robot, kind, cycle, line);
    } catch (const BadField& e) {
      store_bad_line(match, *robot, line, fmt::format("{}: {}", kind, e.what()));
      return false;
    }
    auto& counters = counters_[key];
    ++counters.lines;
    counters.last_cycle = std::max(counters.last_cycle, cycle);
    return true;
  } catch (const std::exception& e) {
    return tl::unexpected(storage_failed(e));
  }
}

void Recorder::store_telemetry(std::int64_t match, const RobotId& robot, std::string_view kind,
                               int cycle, std::string_view line) {
  // Every field is read (and checked) before anything is stored, so a bad
  // line leaves no row behind.
  if (kind == "say" || kind == "blocked" || kind == "heard") {
    const auto text = text_field(fields_, "text");
    const auto message_kind = text_field(fields_, "kind");
    std::optional<std::string_view> layer;
    std::optional<int> from;
    if (kind == "heard") {
      from = int_field(fields_, "from");
    } else {
      layer = text_field(fields_, "layer");
    }
    const std::string_view direction = kind == "say" ? "sent" : kind;
    message_rows_.add(match, cycle, robot.side, robot.unum, direction, layer, message_kind, text,
                      from);
    if (kind == "say") {
      messages_.said(match, robot.side, robot.unum, cycle, std::string(text), std::string(*layer));
    } else if (kind == "blocked") {
      messages_.blocked(match, robot.side, std::string(*layer));
    } else {
      messages_.heard(match, robot.side, *from, cycle, std::string(text));
    }
  } else if (kind == "utility") {
    const auto what = text_field(fields_, "what");
    const int target = int_field(fields_, "target");
    const double utility = real_field(fields_, "utility");
    const int wire = int_field(fields_, "wire");
    utility_rows_.add(match, cycle, robot.side, robot.unum, what, target, utility, wire);
  } else if (kind == "bid") {
    const int task = int_field(fields_, "task");
    const int bidder = int_field(fields_, "unum");
    const double utility = real_field(fields_, "utility");
    const bool own = bool_field(fields_, "own");
    bid_rows_.add(match, cycle, robot.side, robot.unum, task, bidder, utility, own);
  } else if (kind == "award") {
    const int task = int_field(fields_, "task");
    const auto assignees = assignees_field(fields_);
    const bool reassigned = bool_field(fields_, "reassigned");
    const bool self = bool_field(fields_, "self");
    award_rows_.add(match, cycle, robot.side, robot.unum, task, assignees, reassigned, self);
  } else if (kind == "cycle_stats") {
    const int decision_us = int_field(fields_, "decision_us");
    const Field& task = required(fields_, "task");
    if (task.type != FieldType::Null && !task.is_integer()) {
      throw BadField("task must be an integer or null");
    }
    const std::optional<int> held =
        task.type == FieldType::Null ? std::nullopt : std::optional(int_field(fields_, "task"));
    const std::int64_t dropped =
        fields_.find("dropped") ? number_field<std::int64_t>(fields_, "dropped") : 0;
    cycle_stats_rows_.add(match, robot.side, robot.unum, cycle, decision_us);
    held_tasks_[{match, robot.side, robot.unum}] = held;
    if (dropped > 0) update_run_dropped(match, robot, dropped);
  } else if (kind == "task_state") {
    store_task_state(match, robot, cycle);
  } else if (kind == "telemetry_end") {
    const auto sent = number_field<std::int64_t>(fields_, "sent");
    const auto dropped = number_field<std::int64_t>(fields_, "dropped");
    execute(db_,
            "UPDATE robot_runs SET agent_sent = ?, agent_dropped = ? WHERE id = "
            "(SELECT MAX(id) FROM robot_runs WHERE match_id = ? AND side = ? AND unum = ?)",
            sent, dropped, match, robot.side, robot.unum);
    add_telemetry_event(match, robot, kind, cycle, line);
  } else if (kind == "telemetry_overflow") {
    update_run_dropped(match, robot, number_field<std::int64_t>(fields_, "dropped_total"));
    add_telemetry_event(match, robot, kind, cycle, line);
  } else {
    add_telemetry_event(match, robot, kind, cycle, line);
  }
}

void Recorder::store_task_state(std::int64_t match, const RobotId& robot, int cycle) {
  const int task = int_field(fields_, "task");
  const Field& from = required(fields_, "from");
  if (from.type != FieldType::Null && from.type != FieldType::String) {
    throw BadField("from must be a string or null");
  }
  const auto to_text = text_field(fields_, "to");
  const auto to = parse_task_status(to_text);
  if (!to) throw BadField(fmt::format("'{}' is not a task status", to_text));
  const auto assignees = assignees_field(fields_);
  const bool reassigned = bool_field(fields_, "reassigned");
  const auto reason = fields_.find("reason") ? text_field(fields_, "reason") : "";
  // The lifecycle decides whether the report moves the task; it is history
  // either way. A report of a task the robot's side does not have is kept too.
  auto stored = find_task(db_, match, task);
  if (stored && stored->side != robot.side) stored.reset();
  const bool open = stored && !is_final(stored->status);
  const bool applies =
      stored && report_applies(stored->status, stored->status_cycle, *to, cycle);
  auto& insert = db_.statement(
      "INSERT INTO task_events (match_id, task, side, unum, cycle, from_state, to_state, "
      "assignees, reassigned, reason, applied) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  insert.bind(1, match);
  insert.bind(2, task);
  insert.bind(3, robot.side);
  insert.bind(4, robot.unum);
  insert.bind(5, cycle);
  if (from.type == FieldType::Null) {
    insert.bind(6);
  } else {
    insert.bind(6, std::string(from.text));
  }
  insert.bind(7, std::string(to_text));
  insert.bind(8, std::string(assignees));
  insert.bind(9, reassigned ? 1 : 0);
  insert.bind(10, std::string(reason));
  insert.bind(11, applies ? 1 : 0);
  insert.exec();
  if (!open) return;
  // While the task is open every report counts towards its first award and
  // its reassignments (distinct cycles with a reassigned report, several
  // robots report each); status and assignees change only when it applies.
  auto& update = db_.statement(
      "UPDATE tasks SET "
      "status = CASE WHEN :applies THEN :to ELSE status END, "
      "assignees = CASE WHEN :applies THEN :assignees ELSE assignees END, "
      "status_cycle = CASE WHEN :applies THEN MAX(status_cycle, :cycle) ELSE status_cycle END, "
      "ended_cycle = CASE WHEN :applies AND :final THEN :cycle ELSE ended_cycle END, "
      "end_reason = CASE WHEN :applies AND :final THEN :reason ELSE end_reason END, "
      "awarded_cycle = CASE WHEN :to = 'awarded' AND (awarded_cycle IS NULL OR "
      ":cycle < awarded_cycle) THEN :cycle ELSE awarded_cycle END, "
      "reassignments = CASE WHEN :reassigned THEN (SELECT COUNT(DISTINCT cycle) FROM "
      "task_events e WHERE e.match_id = :match AND e.task = :task AND e.side = :side AND "
      "e.reassigned = 1) ELSE reassignments END "
      "WHERE match_id = :match AND id = :task AND side = :side");
  update.bind(":applies", applies ? 1 : 0);
  update.bind(":final", is_final(*to) ? 1 : 0);
  update.bind(":cycle", cycle);
  update.bind(":to", std::string(to_text));
  update.bind(":assignees", std::string(assignees));
  update.bind(":reason", std::string(reason));
  update.bind(":reassigned", reassigned ? 1 : 0);
  update.bind(":match", match);
  update.bind(":task", task);
  update.bind(":side", robot.side);
  update.exec();
}

void Recorder::discard_rows() {
  for (auto* rows : {&message_rows_, &utility_rows_, &bid_rows_, &award_rows_,
                     &cycle_stats_rows_, &event_rows_}) {
    rows->clear();
  }
  held_tasks_.clear();
}

StoreError Recorder::storage_failed(const std::exception& e) {
  auto error = internal(e);
  if (!storage_failure_) storage_failure_ = error;
  return error;
}

std::optional<StoreError> Recorder::take_storage_failure() {
  return std::exchange(storage_failure_, std::nullopt);
}

void Recorder::forget_uncommitted() {
  discard_rows();
  counters_.clear();
  (void)messages_.take();
  known_robots_.clear();
  storage_failure_.reset();
}

void Recorder::write_rows() {
  try {
    for (auto* rows : {&message_rows_, &utility_rows_, &bid_rows_, &award_rows_,
                       &cycle_stats_rows_, &event_rows_}) {
      if (!rows->empty()) rows->write(db_);
    }
  } catch (...) {
    discard_rows();
    throw;
  }
  for (const auto& [key, task] : held_tasks_) {
    auto& held = db_.statement(
        "UPDATE robots SET task = ?1 WHERE match_id = ?2 AND side = ?3 AND unum = ?4 "
        "AND task IS NOT ?1");
    bind_optional(held, 1, task);
    held.bind(2, std::get<0>(key));
    held.bind(3, std::get<1>(key));
    held.bind(4, std::get<2>(key));
    held.exec();
  }
  held_tasks_.clear();
}

Result<void> Recorder::apply_counters() {
  try {
    write_rows();
    for (const auto& [key, counters] : counters_) {
      execute(db_,
              "UPDATE robots SET lines_received = lines_received + ?, bad_lines = bad_lines + ?, "
              "last_cycle = MAX(last_cycle, ?) WHERE match_id = ? AND side = ? AND unum = ?",
              counters.lines, counters.bad, counters.last_cycle, std::get<0>(key),
              std::get<1>(key), std::get<2>(key));
    }
    counters_.clear();
    for (const auto& [key, delta] : messages_.take()) {
      if (delta == 0) continue;
      execute(db_,
              "INSERT INTO message_counts (match_id, side, layer, direction, count) "
              "VALUES (?, ?, ?, ?, ?) ON CONFLICT (match_id, side, layer, direction) "
              "DO UPDATE SET count = count + excluded.count",
              std::get<0>(key), std::get<1>(key), std::get<2>(key), std::get<3>(key), delta);
    }
    return {};
  } catch (const std::exception& e) {
    discard_rows();
    counters_.clear();
    return tl::unexpected(storage_failed(e));
  }
}

Result<void> Recorder::set_robot_stamina(std::int64_t match, const RobotId& robot,
                                         double stamina) {
  try {
    write_rows();
    auto& update = db_.statement(
        "UPDATE robots SET stamina = ? WHERE match_id = ? AND side = ? AND unum = ?");
    update.bind(1, stamina);
    update.bind(2, match);
    update.bind(3, robot.side);
    update.bind(4, robot.unum);
    if (update.exec() == 0) {
      return tl::unexpected(robot_not_found(match, robot.str()));
    }
    return {};
  } catch (const std::exception& e) {
    return tl::unexpected(storage_failed(e));
  }
}

Result<void> Recorder::add_manager_dropped(std::int64_t match, std::string_view robot_text,
                                           std::uint64_t count) {
  try {
    write_rows();
    if (const auto robot = RobotId::parse(robot_text)) {
      auto& update = db_.statement(
          "UPDATE robots SET manager_dropped = manager_dropped + ? "
          "WHERE match_id = ? AND side = ? AND unum = ?");
      update.bind(1, static_cast<std::int64_t>(count));
      update.bind(2, match);
      update.bind(3, robot->side);
      update.bind(4, robot->unum);
      update.exec();
    }
    auto& total = db_.statement(
        "UPDATE matches SET telemetry_dropped = telemetry_dropped + ? WHERE id = ?");
    total.bind(1, static_cast<std::int64_t>(count));
    total.bind(2, match);
    if (total.exec() == 0) {
      return tl::unexpected(match_not_found(match));
    }
    return {};
  } catch (const std::exception& e) {
    return tl::unexpected(storage_failed(e));
  }
}

}  // namespace hamr::server::store
