#include "cli/watch/field_renderer.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "tests/cli/watch/crafted_frame.hpp"

namespace hamr::cli::watch {
namespace {

using nlohmann::json;

TEST(FieldRendererTest, PlainGolden) {
  EXPECT_EQ(FieldRenderer().render(crafted_frame(), false),
            " +-------------------------------------+-------------------------------------+\n"
            " |                                     |                                     |\n"
            " |                                     |                                     |\n"
            " |                                     |                                     |\n"
            " |                                     |                                     |\n"
            " |-----------+                  10     |                         +-----------|\n"
            " |           |                         |                         |           |\n"
            " |           |                         |                         |           |\n"
            " |           |                         |                         |           |\n"
            " |---+       |                     ....|....                     |       +---|\n"
            "[|   |       |                   ...   |   ...                   |       |   |]\n"
            "[|   |       |                  ..     |o    ..                  |       |   |]\n"
            "[| G |       |                  .      |      .                  |       | g |]\n"
            "[|   |       |                  ..     |     ..                  |       |   |]\n"
            "[|   |       |                   ...   |   ...                   |       |   |]\n"
            " |---+       |                     ....|....                     |       +---|\n"
            " |           |   i                     |                         |           |\n"
            " |           |                         |             7           |           |\n"
            " |           |                         |                         |           |\n"
            " |-----------+                         |                         +-----------|\n"
            " |                                     |                                     |\n"
            " |                                     |                                     |\n"
            " |                                     |                                     |\n"
            " |                                     |                                     |\n"
            " +-------------------------------------+-------------------------------------+k\n");
}

TEST(FieldRendererTest, EmptyFrameIsTheBarePitch) {
  const auto text = FieldRenderer().render(json{{"type", "frame"}}, false);
  EXPECT_EQ(text.find_first_of("0123456789abcdefghijkGgo"), std::string::npos) << text;
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), FieldRenderer::kRows);
}

TEST(FieldRendererTest, ScaleMapsThePitchOntoTheGrid) {
  EXPECT_EQ(FieldRenderer::column_of(-52.5), 1);
  EXPECT_EQ(FieldRenderer::column_of(0.0), 39);
  EXPECT_EQ(FieldRenderer::column_of(52.5), FieldRenderer::kColumns);
  EXPECT_EQ(FieldRenderer::column_of(-60.0), 0);
  EXPECT_EQ(FieldRenderer::column_of(60.0), FieldRenderer::kWidth - 1);
  EXPECT_EQ(FieldRenderer::row_of(-34.0), 0);
  EXPECT_EQ(FieldRenderer::row_of(0.0), 12);
  EXPECT_EQ(FieldRenderer::row_of(34.0), FieldRenderer::kRows - 1);
  EXPECT_EQ(FieldRenderer::row_of(40.0), FieldRenderer::kRows - 1);
}

TEST(FieldRendererTest, ColourModeDrawsNumbersInTeamColoursAndGoaliesReversed) {
  const auto text = FieldRenderer().render(crafted_frame(), true);
  EXPECT_NE(text.find("\x1b[1;33m10\x1b[0m"), std::string::npos);
  EXPECT_NE(text.find("\x1b[1;33m7\x1b[0m"), std::string::npos);
  EXPECT_NE(text.find("\x1b[1;36m9\x1b[0m"), std::string::npos);
  EXPECT_NE(text.find("\x1b[1;36m11\x1b[0m"), std::string::npos);
  EXPECT_NE(text.find("\x1b[1;7;33m1\x1b[0m"), std::string::npos);
  EXPECT_NE(text.find("\x1b[1;7;36m1\x1b[0m"), std::string::npos);
  EXPECT_NE(text.find("\x1b[1;37mo\x1b[0m"), std::string::npos);
  EXPECT_EQ(text.find("G"), std::string::npos);
}

}  // namespace
}  // namespace hamr::cli::watch
