#include "cli/render/table.hpp"

#include <gtest/gtest.h>

namespace hamr::cli::render {
namespace {

TEST(TableTest, AlignsColumnsAndTrimsTrailingBlanks) {
  Table table({"ID", "NAME", "SCORE", "NOTE"});
  table.align_right(0);
  table.align_right(2);
  table.add_row({"1", "HAMR", "2", ""});
  table.add_row({"12", "Reactive", "10", "late"});
  EXPECT_EQ(table.render(),
            "ID  NAME      SCORE  NOTE\n"
            " 1  HAMR          2\n"
            "12  Reactive     10  late\n");
}

TEST(TableTest, MissingCellsAreBlankAndExtraCellsDropped) {
  Table table({"A", "B"});
  table.add_row({"x"});
  table.add_row({"y", "z", "dropped"});
  EXPECT_EQ(table.render(), "A  B\nx\ny  z\n");
}

TEST(TableTest, WidthsCountCodePoints) {
  EXPECT_EQ(display_width("Düsseldorf"), 10U);
  Table table({"CITY", "X"});
  table.add_row({"Düsseldorf", "1"});
  table.add_row({"Ulm", "2"});
  EXPECT_EQ(table.render(), "CITY        X\nDüsseldorf  1\nUlm         2\n");
}

TEST(TableTest, EmptyUntilARowIsAdded) {
  Table table({"A"});
  EXPECT_TRUE(table.empty());
  EXPECT_EQ(table.render(), "A\n");
  table.add_row({"1"});
  EXPECT_FALSE(table.empty());
}

}  // namespace
}  // namespace hamr::cli::render
