#include "server/store/database.hpp"

#include <unistd.h>

#include <atomic>
#include <exception>
#include <filesystem>

#include <fmt/format.h>

#include "server/store/migrations.hpp"

namespace hamr::server::store {

namespace {

constexpr int kBusyTimeoutMs = 5000;
// The writer's page cache (KiB, as PRAGMA cache_size takes it when
// negative): telemetry rows land on a few dozen hot leaf pages per index,
// but the interior pages above them and the pages a checkpoint has just
// written back must stay cached too, or every batch reads them again.
constexpr int kWriterCacheKiB = 64 * 1024;
constexpr std::string_view kMemoryPrefix = "file:hamr-memory-";

bool is_memory_uri(std::string_view path) { return path.starts_with(kMemoryPrefix); }

std::string fresh_memory_uri() {
  static std::atomic<unsigned> counter{0};
  return fmt::format("{}{}-{}?mode=memory&cache=shared", kMemoryPrefix, ::getpid(),
                     counter.fetch_add(1));
}

}  // namespace

Database::Database(std::unique_ptr<SQLite::Database> db, std::string uri)
    : db_(std::move(db)), uri_(std::move(uri)) {}

Database::Database(Database&&) noexcept = default;
Database& Database::operator=(Database&& other) noexcept {
  if (this != &other) {
    statements_.clear();
    db_ = std::move(other.db_);
    uri_ = std::move(other.uri_);
    statements_ = std::move(other.statements_);
  }
  return *this;
}

Database::~Database() {
  // Statements must be finalised before their connection closes.
  statements_.clear();
}

Result<Database> Database::open(const std::string& path, Mode mode) {
  const std::string uri = path == ":memory:" ? fresh_memory_uri() : path;
  const bool memory = is_memory_uri(uri);
  if (mode == Mode::Read && !memory && !std::filesystem::exists(uri)) {
    return tl::unexpected(StoreError{kOpenFailed, fmt::format("no database at {}", uri)});
  }
  int flags = (mode == Mode::Write ? SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE
                                   : SQLite::OPEN_READONLY) |
              SQLite::OPEN_NOMUTEX;
  if (memory) flags |= SQLite::OPEN_URI;
  std::unique_ptr<SQLite::Database> db;
  try {
    db = std::make_unique<SQLite::Database>(uri, flags, kBusyTimeoutMs);
    if (memory) {
      // Shared-cache connections lock whole tables; reading uncommitted data
      // keeps readers from failing with SQLITE_LOCKED while the writer works.
      db->exec("PRAGMA read_uncommitted = ON");
    }
    if (mode == Mode::Write) {
      if (!memory) db->exec("PRAGMA journal_mode = WAL");
      db->exec("PRAGMA synchronous = NORMAL");
      db->exec("PRAGMA foreign_keys = ON");
      db->exec(fmt::format("PRAGMA cache_size = -{}", kWriterCacheKiB));
    }
  } catch (const std::exception& e) {
    return tl::unexpected(
        StoreError{kOpenFailed, fmt::format("cannot open database {}: {}", uri, e.what())});
  }
  if (mode == Mode::Write) {
    if (auto migrated = apply_migrations(*db); !migrated) {
      return tl::unexpected(migrated.error());
    }
    try {
      // The writer's statement journals in memory: each multi-row INSERT
      // (BulkInsert) keeps the pages it changes as they were, to undo that
      // statement alone, and past 64 KiB SQLite spilled them to a temporary
      // file: about 1 GB of writes a game for a 33 MB record (the writer's
      // largest system time). A failed statement is undone the same way
      // from memory. Set after the migrations, whose index builds may sort
      // more than memory should hold.
      db->exec("PRAGMA temp_store = MEMORY");
    } catch (const std::exception& e) {
      return tl::unexpected(
          StoreError{kOpenFailed, fmt::format("cannot open database {}: {}", uri, e.what())});
    }
  } else {
    try {
      const int version = db->execAndGet("PRAGMA user_version").getInt();
      if (version > latest_schema_version()) {
        return tl::unexpected(StoreError{
            kSchemaTooNew, fmt::format("database schema version {} is newer than this binary "
                                       "knows ({})",
                                       version, latest_schema_version())});
      }
    } catch (const std::exception& e) {
      return tl::unexpected(StoreError{kOpenFailed, fmt::format("not a database: {}", e.what())});
    }
  }
  return Database(std::move(db), uri);
}

bool Database::in_memory() const { return is_memory_uri(uri_); }

SQLite::Statement& Database::statement(std::string_view sql) {
  auto it = statements_.find(sql);
  if (it == statements_.end()) {
    std::string key(sql);
    auto statement = std::make_unique<SQLite::Statement>(*db_, key);
    it = statements_.emplace(std::move(key), std::move(statement)).first;
  } else {
    it->second->reset();
    it->second->clearBindings();
  }
  return *it->second;
}

void Database::reset_statements() {
  for (auto& [sql, statement] : statements_) {
    try {
      statement->reset();
    } catch (const SQLite::Exception&) {
      // reset() reports the statement's last step error again; that error
      // was already reported to whoever ran it.
    }
  }
}

}  // namespace hamr::server::store
