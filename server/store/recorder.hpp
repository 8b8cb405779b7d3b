#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "server/store/bulk_insert.hpp"
#include "server/store/database.hpp"
#include "server/store/message_tally.hpp"
#include "server/store/records.hpp"
#include "server/store/robot_id.hpp"
#include "server/store/store_error.hpp"
#include "server/store/telemetry_fields.hpp"

namespace hamr::server::store {

// The write side of the store: every INSERT/UPDATE the manager makes, plus
// the mapping of agent telemetry lines onto tables (docs/database.md).
//
// Works on a Database it borrows (the writer thread's connection; it must
// outlive the Recorder) and runs no transactions of its own: the
// TelemetryWriter wraps each batch in one. Robots must be created
// (add_robot) before their telemetry is ingested.
//
// The high-volume telemetry rows (messages, utilities, bids, awards,
// cycle_stats, and robots.task from cycle_stats) are gathered in memory and
// written with multi-row statements by apply_counters() — or before any
// other method runs, so every write still happens in submission order and
// every method sees the telemetry ingested before it.
//
// Not thread-safe; only the writer thread holds a Recorder. No method throws:
// SQLite failures come back as kInternal.
class Recorder {
 public:
  explicit Recorder(Database& db);
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // The writer's connection, for the tables of other subsystems (the
  // experiments' store) written in the same batch. Writer thread only.
  [[nodiscard]] Database& database() { return db_; }

  // Inserts a match (status "starting") and returns its id.
  [[nodiscard]] Result<std::int64_t> create_match(const NewMatch& match);

  // Applies the set fields of `update`. A status other than starting/running
  // ends the match's message tally memory (docs/database.md). kMatchNotFound
  // for an unknown id.
  [[nodiscard]] Result<void> update_match(std::int64_t match, const MatchUpdate& update);

  // The match is over: its robots still "starting" (no process ever ran for
  // them) become "exited" with pid cleared and no exit fields. Returns how
  // many rows changed.
  [[nodiscard]] Result<int> close_unstarted_robots(std::int64_t match);

  // Creates the robot slot (state "starting"), or renames team/goalie of an
  // existing one. kMatchNotFound for an unknown match.
  [[nodiscard]] Result<void> add_robot(std::int64_t match, const NewRobot& robot);

  // A process for the robot started: state "running", pid set, exit fields
  // cleared, a robot_runs row, and an event robot_started (first run) or
  // robot_restarted (restarts + 1). kRobotNotFound when add_robot was not called.
  [[nodiscard]] Result<void> robot_started(std::int64_t match, const RobotId& robot, int pid,
                                           int cycle);

  // The robot's process ended: state "killed" (killed_by_request) or
  // "exited", exit fields, pid cleared, its run closed, and an event
  // robot_killed (data: signal, tasks it held) or robot_exited (code/signal).
  [[nodiscard]] Result<void> robot_exited(std::int64_t match, const RobotId& robot,
                                          const ProcessExit& exit);

  // Picks the lowest free id of the side's range (left 1..49, right 51..99),
  // stores the task as "queued" and returns the id. kTaskLimit when the
  // range is used up, kMatchNotFound for an unknown match.
  [[nodiscard]] Result<int> create_task(std::int64_t match, const NewTask& task);

  // The manager cancelled the task: status "cancelled" (end_reason
  // "cancelled by request", ended_cycle = cycle, no assignees) and a
  // task_events row (robot null). kTaskNotFound for an unknown task;
  // kTaskFinal, changing nothing, when the task is in a final status already
  // (the message names it).
  [[nodiscard]] Result<void> cancel_task(std::int64_t match, int task, int cycle);

  // The match ended: every task of it still open becomes "expired" with
  // `reason` (task_lifecycle.hpp's match_end_reason()), ended at `cycle` (or
  // its status cycle when later), no assignees, and a task_events row (robot
  // null). Returns the ids of the tasks it closed, by id.
  [[nodiscard]] Result<std::vector<int>> expire_open_tasks(std::int64_t match, int cycle,
                                                           const std::string& reason);

  // Appends a history event. kMatchNotFound for an unknown match.
  [[nodiscard]] Result<void> add_event(std::int64_t match, const NewEvent& event);

  // Start-up repair: every match still "starting"/"running" becomes
  // "aborted" (ended_at now, error "manager restarted", cycle the last cycle
  // seen in any of its records, an event match_aborted at that cycle), its
  // open tasks expire ("match aborted") and its robots that were not
  // exited/killed become "exited" with pid cleared. Returns how many matches
  // were aborted.
  [[nodiscard]] Result<int> mark_interrupted_matches();

  // Deletes a match that is over and its rows in every table (the schema's
  // ON DELETE CASCADE from matches; an experiment game keeps its row with
  // match_id NULL). Rows and counters gathered for the batch are written
  // first, so nothing of the match is written after it. kMatchNotFound;
  // kMatchRunning while it is starting or running.
  [[nodiscard]] Result<void> delete_match(std::int64_t match);

  // Maps one telemetry line of robot `robot` ("left-7") to its table:
  // utility → utilities, bid → bids, award → awards, task_state →
  // task_events + the task's status as the lifecycle allows
  // (task_lifecycle.hpp's report_applies(); a state it does not know makes
  // the line bad), say/heard/blocked → messages, cycle_stats →
  // cycle_stats + robots.task (+ the run's agent_dropped), telemetry_end →
  // the run's agent_sent/agent_dropped + events, telemetry_overflow → the
  // run's agent_dropped + events, every other kind → events (data: the line
  // without cycle/event/robot/team). Counts the line for the robot and
  // advances its last_cycle (written by apply_counters()).
  // Returns true for a telemetry line, false for a line that is not a
  // telemetry JSON object (no integer "cycle" or string "event", or fields of
  // the wrong type): that one is counted (robots.bad_lines) and stored as an
  // event "bad_telemetry" {"line": first 512 bytes, "reason": ...}.
  // Errors: kRobotNotFound (bad id, or a robot add_robot never created; the
  // line is not stored), kInternal.
  [[nodiscard]] Result<bool> ingest(std::int64_t match, std::string_view robot,
                                    std::string_view line);

  // Writes the telemetry rows, the per-robot line counts and last cycles,
  // and the per-layer message counts (message_counts) that ingest()
  // gathered since the last call. The writer calls it once per batch,
  // before the commit; when it fails, rows gathered are lost and the batch
  // must not be committed.
  [[nodiscard]] Result<void> apply_counters();

  // The first storage failure (an SQLite error, reported by any method as
  // kInternal) since the last call, and forgets it. The writer asks once per
  // batch: a batch that had one is rolled back, not committed, because a
  // failed statement may have left part of a write behind, or SQLite may
  // already have rolled the transaction back under the later statements.
  [[nodiscard]] std::optional<StoreError> take_storage_failure();

  // Forgets everything gathered or cached since the last commit (rows,
  // counters, message tallies, held tasks, known robots): the writer calls
  // it after rolling a batch back, so nothing of that batch is written later.
  void forget_uncommitted();

  // The robot's stamina as the monitor last showed it.
  [[nodiscard]] Result<void> set_robot_stamina(std::int64_t match, const RobotId& robot,
                                               double stamina);

  // Adds `count` to the lines the manager's queue dropped for the robot
  // (robots.manager_dropped) and for the match (matches.telemetry_dropped).
  [[nodiscard]] Result<void> add_manager_dropped(std::int64_t match, std::string_view robot,
                                                 std::uint64_t count);

 private:
  using RobotKey = std::tuple<std::int64_t, std::string, int>;
  struct Counters {
    std::int64_t lines = 0;
    std::int64_t bad = 0;
    int last_cycle = 0;
  };

  [[nodiscard]] bool robot_exists(const RobotKey& key);
  [[nodiscard]] bool match_exists(std::int64_t match);
  // Maps the parsed line (fields_) of a known robot; throws BadField (a
  // line of the wrong shape: nothing of it is stored) or SQLite::Exception.
  void store_telemetry(std::int64_t match, const RobotId& robot, std::string_view kind, int cycle,
                       std::string_view line);
  void store_task_state(std::int64_t match, const RobotId& robot, int cycle);
  void store_bad_line(std::int64_t match, const RobotId& robot, std::string_view line,
                      std::string_view reason);
  // Inserts an event at once: the manager's own (write_rows() first).
  void store_event(std::int64_t match, const RobotId& robot, std::string_view kind, int cycle,
                   const nlohmann::json& data);
  // Gathers an event a robot's line reports (data: the line without its
  // stamps) with the batch's other rows: tens of thousands a game, each a
  // statement of its own before.
  void add_telemetry_event(std::int64_t match, const RobotId& robot, std::string_view kind,
                           int cycle, std::string_view line);
  void update_run_dropped(std::int64_t match, const RobotId& robot, std::int64_t dropped);
  // Writes the gathered telemetry rows and held tasks. Every public method
  // but ingest() calls it first, so writes keep their submission order.
  // Throws SQLite::Exception, having discarded what was not written.
  void write_rows();
  void discard_rows();
  // Remembers `e` as the batch's storage failure; returns it as kInternal.
  StoreError storage_failed(const std::exception& e);

  Database& db_;
  std::set<RobotKey> known_robots_;
  std::map<RobotKey, Counters> counters_;
  MessageTally messages_;
  TelemetryFields fields_;  // the line being ingested
  BulkInsert message_rows_;
  BulkInsert utility_rows_;
  BulkInsert bid_rows_;
  BulkInsert award_rows_;
  BulkInsert cycle_stats_rows_;
  BulkInsert event_rows_;  // robots' events (replan, play, exit, …) and bad lines
  std::map<RobotKey, std::optional<int>> held_tasks_;  // latest cycle_stats task per robot
  std::optional<StoreError> storage_failure_;  // first since take_storage_failure()
};

}  // namespace hamr::server::store
