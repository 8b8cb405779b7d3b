#pragma once

#include <span>
#include <string_view>

#include <SQLiteCpp/Database.h>

#include "server/store/store_error.hpp"

namespace hamr::server::store {

// One numbered schema migration, embedded at build time from schema/NNNN_*.sql.
struct Migration {
  int version = 0;         // NNNN: 1, 2, ... without gaps
  std::string_view name;   // the file name, "0001_initial.sql"
  std::string_view sql;    // the whole file
};

// Every migration the binary knows, in version order (generated from the
// files listed in server/store/CMakeLists.txt).
[[nodiscard]] std::span<const Migration> embedded_migrations();

// The newest schema version the binary knows (the last migration's version).
[[nodiscard]] int latest_schema_version();

// Brings `db` up to latest_schema_version(): each migration newer than
// PRAGMA user_version runs in a transaction of its own that also sets
// user_version, so a crash leaves the database at the last whole migration.
// Returns the version found before migrating. A database newer than the
// binary is refused (kSchemaTooNew) and left untouched; a failing migration
// is rolled back and reported (kInternal). Never throws.
[[nodiscard]] Result<int> apply_migrations(SQLite::Database& db);

}  // namespace hamr::server::store
