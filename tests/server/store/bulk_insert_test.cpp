#include "server/store/bulk_insert.hpp"

#include <optional>
#include <string>

#include <gtest/gtest.h>
#include <SQLiteCpp/Statement.h>

#include "server/store/database.hpp"

namespace hamr::server::store {
namespace {

class BulkInsertTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto db = Database::open(":memory:", Database::Mode::Write);
    ASSERT_TRUE(db) << db.error().message;
    db_.emplace(std::move(*db));
    db_->sqlite().exec("CREATE TEMP TABLE rows (id INTEGER PRIMARY KEY, n INTEGER, x REAL, t TEXT)");
  }

  // The table as "id:n:x:t;" per row, NULL as "-".
  std::string dump() {
    SQLite::Statement rows(db_->sqlite(),
                           "SELECT id, quote(n), quote(x), quote(t) FROM rows ORDER BY id");
    std::string out;
    while (rows.executeStep()) {
      out += rows.getColumn(0).getString() + ":" + rows.getColumn(1).getString() + ":" +
             rows.getColumn(2).getString() + ":" + rows.getColumn(3).getString() + ";";
    }
    return out;
  }

  std::optional<Database> db_;
};

TEST_F(BulkInsertTest, WritesEveryRowInOrderWhateverTheCount) {
  // 0, 1, a whole statement, one more, and a sum of every smaller size.
  for (const int count : {0, 1, 64, 65, 127, 200}) {
    BulkInsert rows("rows", {"n", "x", "t"});
    std::string expected;
    for (int i = 0; i < count; ++i) {
      rows.add(i, 0.5, std::to_string(i));
      expected += std::to_string(i + 1) + ":" + std::to_string(i) + ":0.5:'" +
                  std::to_string(i) + "';";
    }
    EXPECT_EQ(rows.rows(), static_cast<std::size_t>(count));
    rows.write(*db_);
    EXPECT_TRUE(rows.empty());
    EXPECT_EQ(dump(), expected) << count << " rows";
    db_->sqlite().exec("DROP TABLE rows");
    db_->sqlite().exec(
        "CREATE TEMP TABLE rows (id INTEGER PRIMARY KEY, n INTEGER, x REAL, t TEXT)");
  }
}

TEST_F(BulkInsertTest, BindsNullsBooleansAndTextWithNulBytes) {
  BulkInsert rows("rows", {"n", "x", "t"});
  rows.add(std::optional<int>(), std::optional<double>(2.25), std::string("a\0b", 3));
  rows.add(true, std::optional<double>(), std::optional<std::string_view>());
  rows.write(*db_);
  EXPECT_EQ(dump(), "1:NULL:2.25:'a';2:1:NULL:NULL;");  // quote() stops at the NUL
  EXPECT_EQ(db_->sqlite().execAndGet("SELECT hex(t) || typeof(t) FROM rows WHERE id = 1").getString(),
            "610062text");
}

TEST_F(BulkInsertTest, ReusesItsBuffersAcrossWrites) {
  BulkInsert rows("rows", {"n", "x", "t"});
  rows.add(1, 1.0, "a much longer text than the small-string buffer holds");
  rows.write(*db_);
  rows.add(2, 2.0, "b");
  rows.write(*db_);
  EXPECT_EQ(dump(),
            "1:1:1.0:'a much longer text than the small-string buffer holds';2:2:2.0:'b';");
}

TEST_F(BulkInsertTest, AFailedWriteForgetsItsRows) {
  db_->sqlite().exec("CREATE TEMP TABLE strict (n INTEGER NOT NULL)");
  BulkInsert rows("strict", {"n"});
  rows.add(1);
  rows.add(std::optional<int>());
  EXPECT_THROW(rows.write(*db_), SQLite::Exception);
  EXPECT_TRUE(rows.empty());
  rows.add(3);
  rows.write(*db_);
  EXPECT_EQ(db_->sqlite().execAndGet("SELECT group_concat(n) FROM strict").getString(), "3");
}

}  // namespace
}  // namespace hamr::server::store
