#include "server/store/checkpointer.hpp"

#include <sqlite3.h>
#include <spdlog/spdlog.h>

namespace hamr::server::store {

Result<std::unique_ptr<Checkpointer>> Checkpointer::open(const std::string& path) {
  // A write connection: a checkpoint writes the database file. The schema is
  // already current, so opening migrates nothing.
  auto db = Database::open(path, Database::Mode::Write);
  if (!db) return tl::unexpected(db.error());
  return std::make_unique<Checkpointer>(std::move(*db));
}

Checkpointer::Checkpointer(Database db) : db_(std::move(db)) {
  thread_ = std::thread([this] { run(); });
}

Checkpointer::~Checkpointer() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_one();
  thread_.join();
}

void Checkpointer::request() {
  {
    std::lock_guard lock(mutex_);
    requested_ = true;
  }
  wake_.notify_one();
}

std::uint64_t Checkpointer::checkpoints() const {
  std::lock_guard lock(mutex_);
  return checkpoints_;
}

void Checkpointer::run() {
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [this] { return requested_ || stopping_; });
      if (stopping_) return;
      requested_ = false;
    }
    // Outside the lock: the writer may ask again meanwhile.
    checkpoint_on(db_.sqlite().getHandle());
  }
}

void Checkpointer::checkpoint_on(sqlite3* db) {
  {
    std::lock_guard running(checkpoint_mutex_);
    const int rc =
        sqlite3_wal_checkpoint_v2(db, nullptr, SQLITE_CHECKPOINT_PASSIVE, nullptr, nullptr);
    if (rc != SQLITE_OK && rc != SQLITE_BUSY) {
      spdlog::warn("store: WAL checkpoint failed: {}", sqlite3_errstr(rc));
    }
  }
  std::lock_guard lock(mutex_);
  ++checkpoints_;
}

}  // namespace hamr::server::store
