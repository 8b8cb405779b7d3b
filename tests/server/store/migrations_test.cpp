#include "server/store/migrations.hpp"

#include <gtest/gtest.h>

namespace hamr::server::store {
namespace {

TEST(MigrationsTest, VersionsAreNumberedWithoutGaps) {
  int expected = 1;
  for (const auto& migration : embedded_migrations()) {
    EXPECT_EQ(migration.version, expected) << migration.name;
    EXPECT_FALSE(migration.sql.empty());
    ++expected;
  }
  EXPECT_EQ(latest_schema_version(), expected - 1);
  EXPECT_EQ(embedded_migrations().front().name, "0001_initial.sql");
}

}  // namespace
}  // namespace hamr::server::store
