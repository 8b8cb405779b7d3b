#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include <nlohmann/json.hpp>

#include "server/store/database.hpp"
#include "server/store/store_error.hpp"

namespace hamr::server::store {

// Paging of a list: limit 1..1000, offset >= 0 (the API validates).
struct Page {
  int limit = 100;
  std::int64_t offset = 0;
};

// GET /matches filters; unset = any.
struct MatchFilter {
  std::optional<std::string> status = std::nullopt;
  std::optional<std::string> team = std::nullopt;          // either side's name
  std::optional<std::string> architecture = std::nullopt;  // either side's architecture
};

// GET /matches/{id}/tasks filters; unset = any.
struct TaskFilter {
  std::optional<std::string> side = std::nullopt;
  std::optional<std::string> status = std::nullopt;
};

// The history lists of a match.
enum class HistoryKind { Events, Utilities, Bids, Awards, Messages };

// History filters; unset = any. from/to are inclusive cycles; kind is the
// event kind (events) or the message kind (messages); direction only
// applies to messages.
struct HistoryFilter {
  std::optional<std::string> robot = std::nullopt;  // "left-4"
  std::optional<int> from = std::nullopt;
  std::optional<int> to = std::nullopt;
  std::optional<std::string> kind = std::nullopt;
  std::optional<std::string> direction = std::nullopt;
};

// Where a streamed history export stands: the (cycle, id) of the last row
// it sent, the list's own order.
struct HistoryCursor {
  int cycle = 0;
  std::int64_t id = 0;
};

// One piece of a streamed history export: CSV records (no header), how many,
// and the cursor after the last (none when the piece is empty).
struct HistoryCsvChunk {
  std::string csv;
  int rows = 0;
  std::optional<HistoryCursor> last;
};

// The read side of the store: every query the API serves, returning JSON in
// the exact shapes of the manager's contract (docs/database.md lists them).
//
// Thread-safe: any number of HTTP threads call it concurrently, also while
// the TelemetryWriter writes. Each call borrows a read-only connection from a
// pool (WAL lets readers and the one writer run together); the pool grows to
// the number of concurrent callers. A match's config never changes, so each
// is parsed once and kept (at most kConfigCacheSize of them). Never throws.
class Queries {
 public:
  // Prepares read access to the database at `uri` (a TelemetryWriter::uri(),
  // so it exists and is migrated). Errors as Database::open.
  [[nodiscard]] static Result<std::unique_ptr<Queries>> open(const std::string& uri);

  explicit Queries(std::string uri);

  // {"items":[match...],"total":N,"limit":L,"offset":O}, newest first.
  [[nodiscard]] Result<nlohmann::json> list_matches(const MatchFilter& filter, Page page);

  // The match object. kMatchNotFound.
  [[nodiscard]] Result<nlohmann::json> match(std::int64_t id);

  // How many matches are "starting" or "running" (for /health).
  [[nodiscard]] Result<std::int64_t> matches_running();

  // {"items":[robot...]} ordered left 1..11 then right 1..11. kMatchNotFound.
  [[nodiscard]] Result<nlohmann::json> robots(std::int64_t match);

  // One robot object. kMatchNotFound, kRobotNotFound (also for a bad id).
  [[nodiscard]] Result<nlohmann::json> robot(std::int64_t match, const std::string& robot);

  // {"items":[task...],"total":N,"limit":L,"offset":O}, by id; each task with
  // its events. kMatchNotFound.
  [[nodiscard]] Result<nlohmann::json> tasks(std::int64_t match, const TaskFilter& filter,
                                             Page page);

  // One task object with its events. kMatchNotFound, kTaskNotFound.
  [[nodiscard]] Result<nlohmann::json> task(std::int64_t match, int task);

  // {"items":[...],"total":N,"limit":L,"offset":O} of one history kind,
  // ordered by cycle then insertion. kMatchNotFound; kRobotNotFound for a
  // robot filter that is not "side-unum".
  [[nodiscard]] Result<nlohmann::json> history(std::int64_t match, HistoryKind kind,
                                               const HistoryFilter& filter, Page page);

  // The same page rendered as CSV (RFC 4180: header row, CRLF line ends,
  // fields with , " CR LF quoted; JSON values such as data/assignees as
  // their compact JSON text; null as an empty field).
  [[nodiscard]] Result<std::string> history_csv(std::int64_t match, HistoryKind kind,
                                                const HistoryFilter& filter, Page page);

  // The rows of a history list after `after` (or, without a cursor, from
  // the start after skipping `offset` rows), at most `rows` of them, as CSV
  // records in history_csv's format without the header. Each chunk is its
  // own read: a whole export of a big list is a series of short reads
  // seeking on (cycle, id) through the list's index, so memory and the time
  // a snapshot is held stay bounded; rows a running match stores behind the
  // cursor meanwhile are not sent. kMatchNotFound, kRobotNotFound.
  [[nodiscard]] Result<HistoryCsvChunk> history_csv_chunk(std::int64_t match, HistoryKind kind,
                                                          const HistoryFilter& filter,
                                                          std::optional<HistoryCursor> after,
                                                          std::int64_t offset, int rows);

  // The matches a retention rule lets go, oldest first: of the matches that
  // are over (not starting/running), all but the newest `keep_matches` (by
  // id), and those that ended (or, without an end, were created) more than
  // `keep_days` days before `now` (ISO 8601 UTC, e.g. "2026-12-22T03:00:00Z").
  // An unset rule lets none go.
  [[nodiscard]] Result<std::vector<std::int64_t>> matches_past_retention(
      std::optional<int> keep_matches, std::optional<int> keep_days, const std::string& now);

  // The match summary (score, cycles, messages per side per layer, task
  // counts, kills with reawarded_after_cycles, the auction's agreement per
  // side (task_agreement.hpp), telemetry stored/dropped).
  // kMatchNotFound.
  [[nodiscard]] Result<nlohmann::json> summary(std::int64_t match);

  // {"match":M,"from":F,"to":T,"messages":{"left":{layer:{sent,heard,blocked}},
  // "right":…}}: the messages stored for cycles from..to (inclusive), per
  // side and layer as the summary counts them (a heard under the layer of
  // the say it repeats, found among the says from kHeardWindowCycles before
  // `from` on; else "unknown"); the rows are read in cycle order, so a
  // replay sums windows into the counts up to a cycle. Costs a scan of the
  // window's rows on the messages_by_cycle index. kMatchNotFound.
  [[nodiscard]] Result<nlohmann::json> message_counts(std::int64_t match, int from, int to);

  // {"match":M,"width":W,"direction":D,"items":[{"bin","cycle_from","cycle_to",
  // "side","layer","count"}…]}: the stored messages of `direction` ("sent",
  // "heard", "blocked") counted per bin of `width` (>= 1) cycles (a message
  // of cycle c is in bin c / width; cycle_from..cycle_to are the bin's
  // cycles), side and layer as stored ("none" for a heard message, which is
  // stored without one; message_counts resolves it, this does not). Only
  // bins with a message are listed, ordered by bin, side, layer; every row
  // is counted once, however long the match. Costs one GROUP BY over the
  // match's rows on the messages_by_cycle index. kMatchNotFound.
  [[nodiscard]] Result<nlohmann::json> message_series(std::int64_t match, int width,
                                                      const std::string& direction);

  // {"match":M,"width":W,"items":[{"bin","cycle_from","cycle_to","robot","best"}…]}:
  // per bin of `width` (>= 1) cycles and robot, the highest utility the
  // robot reported in the bin over every `what` and target. Only robots
  // that reported in the bin are listed, ordered by bin then robot (left
  // 1..11, right 1..11). Costs one GROUP BY over the match's rows on the
  // utilities_by_cycle index. kMatchNotFound.
  [[nodiscard]] Result<nlohmann::json> utility_series(std::int64_t match, int width);

  // The column names of a history kind, in item and CSV order.
  [[nodiscard]] static std::vector<std::string> history_columns(HistoryKind kind);

 private:
  class Lease;
  [[nodiscard]] Result<std::unique_ptr<Database>> acquire();
  void release(std::unique_ptr<Database> db);
  // Runs body(Database&) -> Result<T> on a pooled connection; an exception
  // from SQLite becomes kInternal.
  template <class T, class Body>
  [[nodiscard]] Result<T> with_connection(Body&& body);
  // The same inside one read snapshot, after checking that `match` exists
  // (kMatchNotFound otherwise).
  template <class T, class Body>
  [[nodiscard]] Result<T> with_match(std::int64_t match, Body&& body);

  // The parsed config of match `id`, whose stored text is `text`.
  [[nodiscard]] nlohmann::json config_of(std::int64_t id, const char* text);

  static constexpr std::size_t kConfigCacheSize = 4096;

  std::string uri_;
  std::mutex mutex_;
  std::vector<std::unique_ptr<Database>> idle_;
  std::mutex configs_mutex_;
  std::unordered_map<std::int64_t, nlohmann::json> configs_;
};

}  // namespace hamr::server::store
