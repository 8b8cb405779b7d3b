#include "cli/watch/field_renderer.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace hamr::cli::watch {
namespace {

using nlohmann::json;

// Both goalies, a two-digit left player, players on each half, a right
// player off the pitch (clamped to the corner) and the ball just right of
// the halfway line.
json crafted_frame() {
  return json::parse(R"({"type":"frame","match":1,"cycle":123,"play_mode":"play_on",
    "score":{"left":1,"right":0},"ball":{"x":1.2,"y":-3.4,"vx":0.1,"vy":0.0},
    "players":[
      {"side":"left","unum":1,"x":-50.0,"y":0.0,"body":0.0,"neck":0.0,"goalie":true,"stamina":8000.0},
      {"side":"left","unum":10,"x":-10.0,"y":-20.0,"goalie":false},
      {"side":"left","unum":7,"x":20.0,"y":15.0,"goalie":false},
      {"side":"right","unum":1,"x":50.0,"y":1.0,"goalie":true},
      {"side":"right","unum":9,"x":-30.0,"y":10.0,"goalie":false},
      {"side":"right","unum":11,"x":53.5,"y":36.0,"goalie":false}]})");
}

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
