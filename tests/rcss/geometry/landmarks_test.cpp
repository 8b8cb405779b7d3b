#include "rcss/geometry/landmarks.hpp"

#include <set>
#include <string>

#include <gtest/gtest.h>

namespace hamr::rcss::geometry {
namespace {

using Eigen::Vector2d;

TEST(LandmarksTest, FiftyFiveInSeeOrder) {
  const auto all = landmarks();
  ASSERT_EQ(all.size(), 55u);
  EXPECT_EQ(all.front().name, "f c");
  EXPECT_EQ(all[3].name, "f r t");
  EXPECT_EQ(all[8].name, "g r");
  EXPECT_EQ(all[13].name, "f p r b");
  EXPECT_EQ(all[19].name, "f t 0");
  EXPECT_EQ(all[30].name, "f b 0");
  EXPECT_EQ(all[41].name, "f r 0");
  EXPECT_EQ(all[48].name, "f l 0");
  EXPECT_EQ(all.back().name, "f l b 30");
  std::set<std::string_view> names;
  for (const Landmark& landmark : all) {
    names.insert(landmark.name);
  }
  EXPECT_EQ(names.size(), 55u);
}

TEST(LandmarksTest, PositionsAreGlobal) {
  EXPECT_EQ(find_landmark("f c")->position, Vector2d(0.0, 0.0));
  EXPECT_EQ(find_landmark("f r t")->position, Vector2d(52.5, -34.0));
  EXPECT_EQ(find_landmark("f g l b")->position, Vector2d(-52.5, 7.01));
  EXPECT_EQ(find_landmark("f p r c")->position, Vector2d(36.0, 0.0));
  EXPECT_EQ(find_landmark("f p l t")->position, Vector2d(-36.0, -20.16));
  EXPECT_EQ(find_landmark("f t l 40")->position, Vector2d(-40.0, -39.0));
  EXPECT_EQ(find_landmark("f b r 50")->position, Vector2d(50.0, 39.0));
  EXPECT_EQ(find_landmark("f r t 10")->position, Vector2d(57.5, -10.0));
  EXPECT_EQ(find_landmark("f l b 30")->position, Vector2d(-57.5, 30.0));
}

TEST(LandmarksTest, GoalsAreTheOnlyGoalKind) {
  int goals = 0;
  for (const Landmark& landmark : landmarks()) {
    const bool goal = landmark.kind == LandmarkKind::Goal;
    goals += goal ? 1 : 0;
    EXPECT_EQ(goal, landmark.name.starts_with("g ")) << landmark.name;
    EXPECT_EQ(std::string(landmark.long_name),
              std::string(goal ? "goal" : "flag") + std::string(landmark.name.substr(1)));
  }
  EXPECT_EQ(goals, 2);
  EXPECT_EQ(find_landmark("g l")->position, Vector2d(-52.5, 0.0));
  EXPECT_EQ(find_landmark("g l")->long_name, "goal l");
}

TEST(LandmarksTest, UnknownNamesAreNotFound) {
  EXPECT_EQ(find_landmark("f x"), nullptr);
  EXPECT_EQ(find_landmark("l l"), nullptr);
  EXPECT_EQ(find_line("f c"), nullptr);
}

TEST(LandmarksTest, LinesBoundThePitch) {
  ASSERT_EQ(lines().size(), 4u);
  const Line* left = find_line("l l");
  ASSERT_NE(left, nullptr);
  EXPECT_EQ(left->start.x(), -52.5);
  EXPECT_EQ(left->end.x(), -52.5);
  EXPECT_EQ(left->long_name, "line l");
  const Line* bottom = find_line("l b");
  ASSERT_NE(bottom, nullptr);
  EXPECT_EQ(bottom->start, Vector2d(-52.5, 34.0));
  EXPECT_EQ(bottom->end, Vector2d(52.5, 34.0));
  EXPECT_EQ(find_line("l t")->start.y(), -34.0);
  EXPECT_EQ(find_line("l r")->start.x(), 52.5);
}

}  // namespace
}  // namespace hamr::rcss::geometry
