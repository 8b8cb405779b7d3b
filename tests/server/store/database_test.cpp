#include "server/store/database.hpp"

#include <unistd.h>

#include <filesystem>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <SQLiteCpp/Database.h>

#include "server/store/migrations.hpp"

namespace hamr::server::store {
namespace {

// A fresh directory for one test's database files, removed afterwards.
class TempDir {
 public:
  TempDir() {
    path_ = std::filesystem::temp_directory_path() /
            ("hamr-store-test-" + std::to_string(::getpid()) + "-" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  [[nodiscard]] std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

int user_version(Database& db) {
  return db.sqlite().execAndGet("PRAGMA user_version").getInt();
}

TEST(DatabaseTest, MigratesAnEmptyFile) {
  TempDir dir;
  auto db = Database::open(dir.file("hamr.db"), Database::Mode::Write);
  ASSERT_TRUE(db) << db.error().message;
  EXPECT_EQ(user_version(*db), latest_schema_version());
  EXPECT_TRUE(db->sqlite().tableExists("matches"));
  EXPECT_TRUE(db->sqlite().tableExists("messages"));
  EXPECT_EQ(db->sqlite().execAndGet("PRAGMA journal_mode").getString(), "wal");
  EXPECT_EQ(db->sqlite().execAndGet("PRAGMA foreign_keys").getInt(), 1);
  EXPECT_EQ(db->sqlite().execAndGet("PRAGMA synchronous").getInt(), 1);  // NORMAL
  EXPECT_EQ(db->sqlite().execAndGet("PRAGMA temp_store").getInt(), 2);   // MEMORY
}

// The statement journal, kept in memory, still undoes a failed multi-row
// INSERT alone: its earlier rows go, the transaction's earlier rows stay.
TEST(DatabaseTest, AFailedMultiRowInsertIsUndoneAloneInItsTransaction) {
  TempDir dir;
  auto db = Database::open(dir.file("hamr.db"), Database::Mode::Write);
  ASSERT_TRUE(db) << db.error().message;
  auto& sql = db->sqlite();
  sql.exec("BEGIN");
  sql.exec(
      "INSERT INTO matches (created_at, config, seed, left_name, left_architecture, right_name, "
      "right_architecture) VALUES ('t', '{}', 1, 'A', 'hamr', 'B', 'reactive')");
  const auto match = sql.getLastInsertRowid();
  std::string rows;
  for (int cycle = 0; cycle < 2000; ++cycle) {
    rows += fmt::format("{}({}, 'left', 1, {}, 5)", rows.empty() ? "" : ", ", match, cycle);
  }
  sql.exec("INSERT INTO cycle_stats (match_id, side, unum, cycle, decision_us) VALUES " + rows);
  // The same rows again, the last of another match, which does not exist.
  EXPECT_THROW(sql.exec("INSERT INTO cycle_stats (match_id, side, unum, cycle, decision_us) "
                        "VALUES " + rows + fmt::format(", ({}, 'left', 1, 0, 5)", match + 1)),
               SQLite::Exception);
  sql.exec("COMMIT");
  EXPECT_EQ(sql.execAndGet("SELECT COUNT(*) FROM cycle_stats").getInt(), 2000);
  EXPECT_EQ(sql.execAndGet("SELECT COUNT(*) FROM matches").getInt(), 1);
}

TEST(DatabaseTest, MigratesMemoryAndSharesItWithReaders) {
  auto db = Database::open(":memory:", Database::Mode::Write);
  ASSERT_TRUE(db) << db.error().message;
  EXPECT_EQ(user_version(*db), latest_schema_version());
  db->sqlite().exec(
      "INSERT INTO matches (created_at, config, seed, left_name, left_architecture, right_name, "
      "right_architecture) VALUES ('t', '{}', 1, 'A', 'hamr', 'B', 'reactive')");
  auto reader = Database::open(db->uri(), Database::Mode::Read);
  ASSERT_TRUE(reader) << reader.error().message;
  EXPECT_EQ(reader->sqlite().execAndGet("SELECT COUNT(*) FROM matches").getInt(), 1);

  auto other = Database::open(":memory:", Database::Mode::Write);
  ASSERT_TRUE(other);
  EXPECT_NE(other->uri(), db->uri());
  EXPECT_EQ(other->sqlite().execAndGet("SELECT COUNT(*) FROM matches").getInt(), 0);
}

TEST(DatabaseTest, ReopenIsANoOp) {
  TempDir dir;
  {
    auto db = Database::open(dir.file("hamr.db"), Database::Mode::Write);
    ASSERT_TRUE(db);
    db->sqlite().exec(
        "INSERT INTO matches (created_at, config, seed, left_name, left_architecture, "
        "right_name, right_architecture) VALUES ('t', '{}', 1, 'A', 'hamr', 'B', 'reactive')");
  }
  auto again = Database::open(dir.file("hamr.db"), Database::Mode::Write);
  ASSERT_TRUE(again) << again.error().message;
  EXPECT_EQ(user_version(*again), latest_schema_version());
  EXPECT_EQ(again->sqlite().execAndGet("SELECT COUNT(*) FROM matches").getInt(), 1);
  auto migrated = apply_migrations(again->sqlite());
  ASSERT_TRUE(migrated);
  EXPECT_EQ(*migrated, latest_schema_version());
}

TEST(DatabaseTest, RefusesANewerSchema) {
  TempDir dir;
  {
    SQLite::Database raw(dir.file("future.db"), SQLite::OPEN_READWRITE | SQLite::OPEN_CREATE);
    raw.exec("CREATE TABLE x (y)");
    raw.exec("PRAGMA user_version = " + std::to_string(latest_schema_version() + 1));
  }
  for (const auto mode : {Database::Mode::Write, Database::Mode::Read}) {
    auto db = Database::open(dir.file("future.db"), mode);
    ASSERT_FALSE(db);
    EXPECT_EQ(db.error().code, kSchemaTooNew);
    EXPECT_NE(db.error().message.find("newer"), std::string::npos);
  }
  SQLite::Database raw(dir.file("future.db"), SQLite::OPEN_READONLY);
  EXPECT_EQ(raw.execAndGet("PRAGMA user_version").getInt(), latest_schema_version() + 1);
  EXPECT_FALSE(raw.tableExists("matches"));
}

TEST(DatabaseTest, RefusesAFileThatIsNotADatabase) {
  TempDir dir;
  {
    std::FILE* f = std::fopen(dir.file("junk.db").c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs("this is not an SQLite file, just some text long enough to have a header", f);
    std::fclose(f);
  }
  auto db = Database::open(dir.file("junk.db"), Database::Mode::Write);
  ASSERT_FALSE(db);
  EXPECT_EQ(db.error().code, kOpenFailed);
}

TEST(DatabaseTest, ReadModeNeedsAnExistingFile) {
  TempDir dir;
  auto db = Database::open(dir.file("missing.db"), Database::Mode::Read);
  ASSERT_FALSE(db);
  EXPECT_EQ(db.error().code, kOpenFailed);
}

TEST(DatabaseTest, CachesPreparedStatements) {
  auto db = Database::open(":memory:", Database::Mode::Write);
  ASSERT_TRUE(db);
  auto& first = db->statement("SELECT ? + 1");
  first.bind(1, 41);
  ASSERT_TRUE(first.executeStep());
  EXPECT_EQ(first.getColumn(0).getInt(), 42);
  auto& second = db->statement("SELECT ? + 1");
  EXPECT_EQ(&first, &second);
  // Reset with bindings cleared: an unbound parameter is NULL.
  ASSERT_TRUE(second.executeStep());
  EXPECT_TRUE(second.getColumn(0).isNull());
}

}  // namespace
}  // namespace hamr::server::store
