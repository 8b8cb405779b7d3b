#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>

#include "server/store/store_error.hpp"

namespace hamr::server::store {

// One SQLite connection, configured for the manager (WAL, synchronous=NORMAL,
// foreign_keys=ON, busy_timeout), with a cache of prepared statements.
//
// A file path opens (and creates) that file. ":memory:" opens a fresh
// in-memory database under a unique shared-cache URI, so more connections
// (Database::open(db.uri(), ...)) see the same data while the first one is
// open; those connections read uncommitted data (shared-cache mode has table
// locks instead of WAL), which the store's single-writer design tolerates.
//
// Owns the connection and its statements (RAII). Not thread-safe: one thread
// uses a Database at a time (the store gives the writer thread its own and
// each query call one from a pool), so connections are opened without
// SQLite's per-call mutex.
class Database {
 public:
  enum class Mode {
    Write,  // read-write, creates the file, applies the migrations
    Read,   // read-only; refuses a schema newer than the binary
  };

  // Opens `path` (a file, ":memory:", or a uri() of another Database).
  // Errors: kOpenFailed (cannot open, not a database), kSchemaTooNew, kInternal
  // (a migration failed). A Read open of a file that does not exist fails.
  [[nodiscard]] static Result<Database> open(const std::string& path, Mode mode);

  Database(Database&&) noexcept;
  Database& operator=(Database&&) noexcept;
  ~Database();

  // What other connections pass to open() to reach the same database: the
  // file path, or the shared-cache URI of an in-memory database.
  [[nodiscard]] const std::string& uri() const { return uri_; }

  // True for a ":memory:" database (no file, no WAL).
  [[nodiscard]] bool in_memory() const;

  // The underlying connection (for transactions and one-off statements).
  [[nodiscard]] SQLite::Database& sqlite() { return *db_; }

  // A prepared statement for `sql`, compiled once per connection and reset
  // with its bindings cleared on every call; finding a cached one allocates
  // nothing. The reference stays valid as long as the Database. Throws
  // SQLite::Exception on a bad statement (a programming error; callers in
  // the store catch it at their boundary).
  SQLite::Statement& statement(std::string_view sql);

  // Resets every cached statement. A statement stopped before SQLITE_DONE
  // keeps its read snapshot open (stale reads, a WAL that cannot be
  // checkpointed), so users call this when they finish a unit of work.
  void reset_statements();

 private:
  Database(std::unique_ptr<SQLite::Database> db, std::string uri);

  // Hashes std::string and std::string_view alike, so a lookup by view
  // builds no key string.
  struct SqlHash {
    using is_transparent = void;
    std::size_t operator()(std::string_view sql) const noexcept {
      return std::hash<std::string_view>{}(sql);
    }
  };

  std::unique_ptr<SQLite::Database> db_;
  std::string uri_;
  std::unordered_map<std::string, std::unique_ptr<SQLite::Statement>, SqlHash, std::equal_to<>>
      statements_;
};

}  // namespace hamr::server::store
