#pragma once

#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "server/store/database.hpp"
#include "server/store/store_error.hpp"

struct sqlite3;

namespace hamr::server::store {

// Runs WAL checkpoints on a thread and connection of its own, so the
// telemetry writer never waits for one. SQLite's automatic checkpoint runs
// inside the commit that crosses the WAL threshold: it copies the WAL into
// the database file and syncs both, and the writer (and the queue behind
// it) stood still for that long. The writer asks with request() after a
// commit; the checkpoint is PASSIVE: it copies what no reader still needs
// and never blocks readers or the writer.
//
// Checkpoints here cannot rewind the WAL while the writer keeps it busy:
// SQLite starts the WAL over only in a write transaction whose snapshot was
// taken after a complete checkpoint, and the writer's next batch begins the
// moment the last one commits. So past a limit the writer checkpoints on
// its own connection between two batches (checkpoint_on()), which then
// finds the passive runs have already copied nearly everything.
//
// Owns its connection and thread (joined by the destructor). request() and
// checkpoints() are thread-safe.
class Checkpointer {
 public:
  // Opens a connection to the database file at `path` and starts the thread.
  // Errors as Database::open.
  [[nodiscard]] static Result<std::unique_ptr<Checkpointer>> open(const std::string& path);

  explicit Checkpointer(Database db);
  Checkpointer(const Checkpointer&) = delete;
  Checkpointer& operator=(const Checkpointer&) = delete;
  ~Checkpointer();

  // Asks for a checkpoint; returns at once. Requests made while one runs
  // are served by one more checkpoint after it.
  void request();

  // Runs a PASSIVE checkpoint on `db` (another connection to the same file,
  // with no transaction open) now, after the one this thread may be running.
  void checkpoint_on(sqlite3* db);

  // Checkpoints run so far.
  [[nodiscard]] std::uint64_t checkpoints() const;

 private:
  void run();

  Database db_;  // used on the thread only
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::mutex checkpoint_mutex_;  // one checkpoint at a time, from either thread
  bool requested_ = false;
  bool stopping_ = false;
  std::uint64_t checkpoints_ = 0;
  std::thread thread_;
};

}  // namespace hamr::server::store
