#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>
#include <type_traits>
#include <utility>
#include <variant>

#include "server/store/checkpointer.hpp"
#include "server/store/database.hpp"
#include "server/store/recorder.hpp"
#include "server/store/store_error.hpp"

struct sqlite3;

namespace hamr::server::store {

// How the writer batches and bounds its queue.
struct WriterOptions {
  // Telemetry lines waiting at most; submit() drops (and counts) beyond it.
  // Manager work (post/call) is never dropped and does not count here.
  std::size_t queue_capacity = 65536;
  // A batch (one transaction) is committed when it holds this many records
  // (each commit rewrites every index page it touched to the WAL, so fewer,
  // larger commits write far less)...
  std::size_t batch_records = 16384;
  // ...or when this much time has passed since its first record. A match
  // sends its lines steadily (about 20 000 a second on a quiet machine), so
  // at the rates of a game this window, not batch_records, sets how many
  // commits a match costs: 50 ms made about 300 a game (1 500 on a loaded
  // machine), 250 ms a fifth of that, 1 s a quarter of that again (the
  // writer's CPU for a full aa game at load 50: 2.42 s -> 2.01 s, its
  // writes 810 -> 691 MB). History trails a live match by as much; call()
  // and flush() never wait for it.
  std::chrono::milliseconds batch_window{1000};
};

// Counters since the writer started (all records, every match).
struct WriterStats {
  std::uint64_t submitted = 0;  // telemetry lines accepted by submit()
  std::uint64_t dropped = 0;    // telemetry lines submit() refused: queue full
  std::uint64_t stored = 0;     // telemetry lines committed (bad lines included)
  std::uint64_t bad_lines = 0;  // lines that were not telemetry JSON
  std::uint64_t failed = 0;     // lines or work SQLite refused (logged)
  std::uint64_t batches = 0;    // transactions committed
  std::uint64_t rolled_back = 0;  // batches rolled back (their records count in failed)
  std::uint64_t checkpoints = 0;  // WAL checkpoints run beside the writer (file databases)
};

// The store's single writer: ONE thread owns the write connection; every
// INSERT/UPDATE of the manager goes through it, in submission order.
//
// Producers on any thread call submit() (telemetry lines, never blocks:
// a full queue drops the line and counts it per match and robot; the counts
// reach robots.manager_dropped and matches.telemetry_dropped with the next
// batch) and post()/call() (manager writes, run on the writer thread with a
// Recorder, never dropped). The thread takes up to batch_records records
// and commits them in one transaction, waiting at most batch_window for a
// batch to fill. flush() waits until everything submitted before it is
// committed.
//
// A batch is all or nothing: when any of its writes meets a storage failure
// (an SQLite error: a full disk, a failing statement) or the commit fails,
// the whole transaction is rolled back, every call() waiter and flush() of
// that batch learns it failed, and its telemetry lines are counted as
// dropped for their robots with the next batch (so the record says what
// was lost). Nothing that was rolled back is reported as stored.
//
// A file database is checkpointed by a Checkpointer beside the writer, so
// no commit waits for the WAL to be copied and synced; past kWalLimitPages
// the writer checkpoints after its commit itself (most pages are copied by
// then), so that the WAL starts over and stays bounded.
//
// Thread-safe: every public method may be called from any thread, except
// that post()/call() work must not call back into the writer's flush() or
// call() (it runs on the writer thread). The destructor commits what is
// queued and joins the thread.
// Why a call() whose result is not a Result<T> has no value: its batch was
// rolled back.
class BatchRolledBack : public std::runtime_error {
 public:
  explicit BatchRolledBack(const StoreError& error) : std::runtime_error(error.message) {}
};

template <class T>
inline constexpr bool is_result_v = false;
template <class T>
inline constexpr bool is_result_v<Result<T>> = true;

class TelemetryWriter {
 public:
  // WAL growth (pages) after which a commit asks the Checkpointer to run
  // (SQLite's own automatic threshold)...
  static constexpr int kWalCheckpointPages = 1000;
  // ...and at which the writer checkpoints itself, so the WAL starts over
  // (64 MiB of 4 KiB pages).
  static constexpr int kWalLimitPages = 16000;

  // Opens (and migrates) the database at `path` (file or ":memory:") and
  // starts the writer thread. Errors as Database::open.
  [[nodiscard]] static Result<std::unique_ptr<TelemetryWriter>> open(const std::string& path,
                                                                     WriterOptions options = {});

  TelemetryWriter(Database db, WriterOptions options);
  TelemetryWriter(const TelemetryWriter&) = delete;
  TelemetryWriter& operator=(const TelemetryWriter&) = delete;
  ~TelemetryWriter();

  // The path other connections (Queries) open to read the same database.
  [[nodiscard]] const std::string& uri() const { return uri_; }

  // Queues one raw telemetry line of robot `robot` ("left-7") of `match`.
  // Returns false when the queue is full: the line is dropped and counted.
  // Never blocks on the database.
  bool submit(std::int64_t match, std::string_view robot, std::string line);

  // Queues manager work; it runs on the writer thread inside the current
  // batch's transaction, after everything queued before it, and like a
  // telemetry line it may wait up to the batch window. Work reports
  // failures as values (Recorder's Results); an exception it throws anyway
  // is caught and logged, and rolls its batch back (it may have written
  // part of what it meant to); a call() waiter of such work gets the
  // rollback, whose message is the exception's.
  void post(std::function<void(Recorder&)> work);

  // Queues manager work and returns a future of its result, ready once the
  // batch holding it is committed (so a reader sees its effect). The batch
  // is committed without waiting for the window. When the batch is rolled
  // back, a Result<T> future holds a kInternal error saying so (whatever the
  // work returned), and any other future holds a BatchRolledBack exception.
  template <class F>
  auto call(F&& work) -> std::future<std::invoke_result_t<F&, Recorder&>> {
    using R = std::invoke_result_t<F&, Recorder&>;
    auto promise = std::make_shared<std::promise<R>>();
    auto future = promise->get_future();
    auto failed = [promise](const StoreError* rollback) { fail(*promise, *rollback); };
    enqueue_work(true, std::move(failed), [work = std::forward<F>(work), promise](
                                              Recorder& recorder) mutable -> Completion {
      if constexpr (std::is_void_v<R>) {
        work(recorder);
        return [promise](const StoreError* rollback) {
          if (rollback) {
            fail(*promise, *rollback);
          } else {
            promise->set_value();
          }
        };
      } else {
        auto result = std::make_shared<R>(work(recorder));
        return [promise, result](const StoreError* rollback) {
          if (rollback) {
            fail(*promise, *rollback);
          } else {
            promise->set_value(std::move(*result));
          }
        };
      }
    });
    return future;
  }

  // Queues manager work like call() (committed without waiting for the
  // window) but returns at once: `done` gets the work's Result once its
  // batch ended, on the writer thread, after the commit (so a reader sees
  // the change) or with a kInternal error when the batch was rolled back.
  // `done` must be quick and must not call back into call()/flush(): hand
  // anything longer to another thread. For work returning a Result<T>.
  template <class F>
  void call_then(F&& work,
                 std::function<void(std::invoke_result_t<F&, Recorder&>)> done) {
    using R = std::invoke_result_t<F&, Recorder&>;
    static_assert(is_result_v<R>, "call_then work returns a Result<T>");
    auto failed = [done](const StoreError* rollback) { done(tl::unexpected(*rollback)); };
    enqueue_work(true, std::move(failed), [work = std::forward<F>(work), done](
                                              Recorder& recorder) mutable -> Completion {
      auto result = std::make_shared<R>(work(recorder));
      return [done, result](const StoreError* rollback) {
        if (rollback) {
          done(tl::unexpected(*rollback));
        } else {
          done(std::move(*result));
        }
      };
    });
  }

  // Blocks until every record and every piece of work queued before this call
  // has been committed or rolled back. Returns the error of the last batch
  // rolled back since the previous flush() returned, if any (so a flush that
  // succeeds means nothing was lost since the one before). Must not be
  // called from the writer thread.
  [[nodiscard]] Result<void> flush();

  // A snapshot of the counters.
  [[nodiscard]] WriterStats stats() const;

 private:
  // What a piece of work does once its batch ended: `rollback` is null when
  // the batch was committed, else why it was rolled back.
  using Completion = std::function<void(const StoreError* rollback)>;

  // Hands a call() waiter the rollback: as a Result's error, else as a
  // BatchRolledBack exception.
  template <class R>
  static void fail(std::promise<R>& promise, const StoreError& rollback) {
    if constexpr (is_result_v<R>) {
      promise.set_value(tl::unexpected(rollback));
    } else {
      promise.set_exception(std::make_exception_ptr(BatchRolledBack(rollback)));
    }
  }
  // Work run on the writer thread; returns its completion (or none).
  using Work = std::function<Completion(Recorder&)>;
  struct Line {
    std::int64_t match = 0;
    std::string robot;
    std::string text;
  };
  struct Job {
    Work work;
    // The waiter's completion when `work` threw or never ran (its batch was
    // rolled back before it).
    Completion failed;
    bool urgent = false;  // someone waits for it: commit without waiting the window
  };
  struct Flush {
    std::shared_ptr<std::promise<Result<void>>> done;
  };
  using Item = std::variant<Line, Job, Flush>;

  using Drops = std::map<std::pair<std::int64_t, std::string>, std::uint64_t>;

  void enqueue_work(bool urgent, Completion failed, Work work);
  void start_checkpointer();
  // sqlite3_wal_hook callback after each commit of the writer's connection.
  static int on_commit(void* self, sqlite3* db, const char* name, int pages);
  [[nodiscard]] static bool is_urgent(const Item& item);
  void run();
  void write_batch(std::deque<Item>& batch, Drops& drops);

  Database db_;
  std::string uri_;
  WriterOptions options_;
  Recorder recorder_;  // used on the writer thread only
  std::unique_ptr<Checkpointer> checkpointer_;  // file databases only
  int wal_pages_ = 0;                             // at the last commit (writer thread)
  int next_checkpoint_pages_ = kWalCheckpointPages;  // WAL size of the next request

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Item> queue_;
  std::size_t queued_lines_ = 0;
  std::size_t urgent_ = 0;  // call() and flush() items queued: commit without waiting
  std::size_t wanted_ = 1;  // queue size at which producers wake the writer
  // Writer thread only: the last rollback not yet reported by a flush(),
  // and the dropped-line counts of rolled-back batches, written with the
  // next batch (they do not wake the writer, so a full disk is not retried
  // in a busy loop).
  std::optional<StoreError> unreported_rollback_;
  Drops rolled_back_drops_;
  Drops pending_drops_;
  WriterStats stats_;
  bool stopping_ = false;

  std::thread thread_;
};

}  // namespace hamr::server::store
