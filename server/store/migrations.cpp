#include "server/store/migrations.hpp"

#include <exception>
#include <string>

#include <SQLiteCpp/Transaction.h>
#include <fmt/format.h>

namespace hamr::server::store {

int latest_schema_version() {
  const auto all = embedded_migrations();
  return all.empty() ? 0 : all.back().version;
}

Result<int> apply_migrations(SQLite::Database& db) {
  int found = 0;
  try {
    found = db.execAndGet("PRAGMA user_version").getInt();
  } catch (const std::exception& e) {
    return tl::unexpected(StoreError{kOpenFailed, fmt::format("not a database: {}", e.what())});
  }
  const int latest = latest_schema_version();
  if (found > latest) {
    return tl::unexpected(StoreError{
        kSchemaTooNew,
        fmt::format("database schema version {} is newer than this binary knows ({}); "
                    "use a newer hamr-manager",
                    found, latest)});
  }
  for (const auto& migration : embedded_migrations()) {
    if (migration.version <= found) continue;
    try {
      // One transaction per migration, user_version inside it: SQLite DDL is
      // transactional, so a crash leaves the last whole migration applied.
      SQLite::Transaction transaction(db);
      db.exec(std::string(migration.sql));
      db.exec(fmt::format("PRAGMA user_version = {}", migration.version));
      transaction.commit();
    } catch (const std::exception& e) {
      return tl::unexpected(
          StoreError{kInternal, fmt::format("migration {} failed: {}", migration.name, e.what())});
    }
  }
  return found;
}

}  // namespace hamr::server::store
