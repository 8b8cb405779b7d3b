#include "rcss/sensors/sense_body.hpp"

#include <gtest/gtest.h>

#include "rcss/sexpr/document.hpp"
#include "rcss/sexpr/reader.hpp"

namespace hamr::rcss::sensors {
namespace {

tl::expected<SenseBody, SensorError> sense_body(std::string_view text) {
  sexpr::Document document;
  auto value = document.read_one(text);
  EXPECT_TRUE(value) << text;
  return parse_sense_body(*value);
}

constexpr const char* kV19Example =
    "(sense_body 9 (view_mode high normal) (stamina 7945 1 130555) (speed 0.24 -30) "
    "(head_angle 29) (kick 1) (dash 1) (turn 0) (say 1) (turn_neck 1) (catch 0) (move 0) "
    "(change_view 0) (change_focus 0) (arm (movable 4) (expires 19) (target 9.6 22) (count 1)) "
    "(focus (target none) (count 0)) (tackle (expires 0) (count 0)) (collision none) "
    "(foul (charged 0) (card none)) (focus_point 0 0))";

TEST(SenseBodyTest, ReadsTheRealV19Example) {
  auto parsed = sense_body(kV19Example);
  ASSERT_TRUE(parsed) << parsed.error().message;
  SenseBody expected;
  expected.time = 9;
  expected.view_quality = commands::ViewQuality::High;
  expected.view_width = commands::ViewWidth::Normal;
  expected.stamina = 7945;
  expected.effort = 1;
  expected.stamina_capacity = 130555;
  expected.speed = 0.24;
  expected.speed_direction = -30;
  expected.head_angle = 29;
  expected.kick_count = 1;
  expected.dash_count = 1;
  expected.turn_count = 0;
  expected.say_count = 1;
  expected.turn_neck_count = 1;
  expected.catch_count = 0;
  expected.move_count = 0;
  expected.change_view_count = 0;
  expected.change_focus_count = 0;
  expected.arm = SenseBody::Arm{4, 19, 9.6, 22, 1};
  expected.focus = SenseBody::Focus{std::nullopt, 0, 0};
  expected.tackle = SenseBody::Tackle{0, 0};
  expected.collision = SenseBody::Collision{false, false, false};
  expected.foul = SenseBody::Foul{0, std::nullopt};
  expected.focus_point = SenseBody::FocusPoint{0, 0};
  EXPECT_EQ(*parsed, expected);
}

TEST(SenseBodyTest, ReadsFocusTargetsCollisionsAndCards) {
  auto parsed = sense_body(
      "(sense_body 120 (view_mode low wide) (stamina 3000.5 0.8 100000) (speed 1.02 5) "
      "(head_angle -90) (kick 5) (dash 300) (turn 40) (say 3) (turn_neck 12) (catch 1) (move 2) "
      "(change_view 4) (arm (movable 0) (expires 0) (target 0 0) (count 0)) "
      "(focus (target r 7) (count 2)) (tackle (expires 8) (count 1)) "
      "(collision (ball) (post)) (foul (charged 3) (card yellow)))");
  ASSERT_TRUE(parsed) << parsed.error().message;
  EXPECT_EQ(parsed->view_quality, commands::ViewQuality::Low);
  EXPECT_EQ(parsed->view_width, commands::ViewWidth::Wide);
  EXPECT_EQ(parsed->dash_count, 300);
  EXPECT_EQ(parsed->focus, (SenseBody::Focus{Side::Right, 7, 2}));
  EXPECT_EQ(parsed->tackle, (SenseBody::Tackle{8, 1}));
  EXPECT_EQ(parsed->collision, (SenseBody::Collision{true, false, true}));
  EXPECT_EQ(parsed->foul, (SenseBody::Foul{3, commands::Card::Yellow}));
  EXPECT_EQ(parsed->change_focus_count, std::nullopt);
  EXPECT_EQ(parsed->focus_point, std::nullopt);
}

TEST(SenseBodyTest, ReadsOldVersionsWithoutTheLaterFields) {
  auto v7 = sense_body(
      "(sense_body 0 (view_mode high normal) (stamina 4000 1) (speed 0 0) (head_angle 0) "
      "(kick 0) (dash 0) (turn 0) (say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0))");
  ASSERT_TRUE(v7) << v7.error().message;
  EXPECT_EQ(v7->stamina_capacity, std::nullopt);
  EXPECT_EQ(v7->arm, std::nullopt);
  EXPECT_EQ(v7->collision, std::nullopt);
  EXPECT_EQ(v7->catch_count, 0);
  auto v4 = sense_body(
      "(sense_body 3 (view_mode high narrow) (stamina 3500 0.9) (speed 0.5) (kick 1) (dash 2) "
      "(turn 3) (say 4))");
  ASSERT_TRUE(v4) << v4.error().message;
  EXPECT_EQ(v4->speed, 0.5);
  EXPECT_EQ(v4->speed_direction, std::nullopt);
  EXPECT_EQ(v4->head_angle, std::nullopt);
  EXPECT_EQ(v4->turn_neck_count, std::nullopt);
  EXPECT_EQ(v4->say_count, 4);
}

TEST(SenseBodyTest, SkipsUnknownFields) {
  auto parsed = sense_body(
      "(sense_body 1 (view_mode high normal) (stamina 1 1) (speed 0) (kick 0) (dash 0) (turn 0) "
      "(say 0) (future_field 1 2 3))");
  ASSERT_TRUE(parsed) << parsed.error().message;
}

TEST(SenseBodyTest, RefusesMalformedFields) {
  for (const char* text : {
           "(sense_body)",
           "(sense_body x (view_mode high normal))",
           "(sense_body 1 (stamina 1 1) (speed 0) (kick 0) (dash 0) (turn 0) (say 0))",
           "(sense_body 1 (view_mode high normal) (speed 0) (kick 0) (dash 0) (turn 0) (say 0))",
           "(sense_body 1 (view_mode high normal) (stamina 1 1) (speed 0) (dash 0) (turn 0) "
           "(say 0))",
           "(sense_body 1 (view_mode medium normal) (stamina 1 1) (speed 0) (kick 0) (dash 0) "
           "(turn 0) (say 0))",
           "(sense_body 1 (view_mode high normal) (stamina 1) (speed 0) (kick 0) (dash 0) "
           "(turn 0) (say 0))",
           "(sense_body 1 (view_mode high normal) (stamina 1 1) (speed 0) (kick 0.5) (dash 0) "
           "(turn 0) (say 0))",
           "(sense_body 1 (view_mode high normal) (stamina 1 1) (speed 0) (kick 0) (dash 0) "
           "(turn 0) (say 0) (arm (movable 0)))",
           "(sense_body 1 (view_mode high normal) (stamina 1 1) (speed 0) (kick 0) (dash 0) "
           "(turn 0) (say 0) (focus (target x 1) (count 0)))",
           "(sense_body 1 (view_mode high normal) (stamina 1 1) (speed 0) (kick 0) (dash 0) "
           "(turn 0) (say 0) (collision (wall)))",
           "(sense_body 1 (view_mode high normal) (stamina 1 1) (speed 0) (kick 0) (dash 0) "
           "(turn 0) (say 0) (foul (charged 0) (card green)))",
           "(sense_body 1 (view_mode high normal) (stamina 1 1) (speed 0) (kick 0) (dash 0) "
           "(turn 0) (say 0) oops)",
       }) {
    sexpr::Document document;
    auto value = document.read_one(text);
    ASSERT_TRUE(value) << text;
    EXPECT_FALSE(parse_sense_body(*value)) << text;
  }
}

}  // namespace
}  // namespace hamr::rcss::sensors
