#include "sim/sensors/sense_body.hpp"

#include <gtest/gtest.h>

#include "rcss/geometry/angles.hpp"
#include "tests/sim/sensors/test_world.hpp"

namespace hamr::sim::sensors {
namespace {

using rcss::geometry::deg_to_rad;
using rcss::geometry::polar;
using testing::join;
using testing::make_test_world;

std::string render(const world::World& w, const world::Player& p) {
  std::string out;
  render_sense_body(out, w, p);
  return out;
}

// The real v19 example of §3.2, rebuilt from the state that produced it.
TEST(SenseBodyTest, MatchesTheCapturedV19Example) {
  world::World w = make_test_world();
  w.time = 9;
  world::Player& p = join(w, rcss::Side::Left, 1, {-10.0, 0.0});
  p.neck = deg_to_rad(30.0);  // (turn_neck 30) → printed 29 (truncation)
  p.stamina = 7945.0;
  p.capacity = 130555.0;
  p.vel = polar(0.2401, p.head() + deg_to_rad(-30.4));
  p.arm_target = p.pos + polar(9.62, p.head() + deg_to_rad(22.7));
  p.arm_movable_cycles = 4;
  p.arm_expires_cycles = 19;
  p.counts.kick = 1;
  p.counts.dash = 1;
  p.counts.say = 1;
  p.counts.turn_neck = 1;
  p.counts.pointto = 1;
  EXPECT_EQ(render(w, p),
            "(sense_body 9 (view_mode high normal) (stamina 7945 1 130555) (speed 0.24 -30) "
            "(head_angle 29) (kick 1) (dash 1) (turn 0) (say 1) (turn_neck 1) (catch 0) (move 0) "
            "(change_view 0) (change_focus 0) (arm (movable 4) (expires 19) (target 9.6 22) "
            "(count 1)) (focus (target none) (count 0)) (tackle (expires 0) (count 0)) "
            "(collision none) (foul (charged 0) (card none)) (focus_point 0 0))");
}

TEST(SenseBodyTest, TruncatesNegativeAnglesTowardZero) {
  world::World w = make_test_world();
  world::Player& p = join(w, rcss::Side::Left, 1, {0.0, 0.0});
  p.neck = deg_to_rad(-44.9);
  p.vel = polar(1.0, p.head() + deg_to_rad(-0.7));
  const std::string text = render(w, p);
  EXPECT_NE(text.find("(speed 1 0)"), std::string::npos) << text;
  EXPECT_NE(text.find("(head_angle -44)"), std::string::npos) << text;
}

TEST(SenseBodyTest, ReportsFocusTackleCollisionsCardAndFocusPoint) {
  world::World w = make_test_world();
  w.time = 120;
  world::Player& p = join(w, rcss::Side::Right, 7, {3.0, 4.0});
  p.view_width = world::ViewWidth::Wide;
  p.attention_side = rcss::Side::Left;
  p.attention_unum = 5;
  p.counts.attentionto = 2;
  p.tackle_cycles = 6;
  p.counts.tackle = 3;
  p.collided_ball = true;
  p.collided_post = true;
  p.foul_charged_cycles = 4;
  p.card = world::Card::Yellow;
  p.focus_dist = 2.5;
  p.focus_dir = deg_to_rad(-20.0);
  p.counts.change_focus = 1;
  const std::string text = render(w, p);
  EXPECT_NE(text.find("(view_mode high wide)"), std::string::npos) << text;
  EXPECT_NE(text.find(" (focus (target l 5) (count 2)) (tackle (expires 6) (count 3)) "
                      "(collision (ball) (post)) (foul (charged 4) (card yellow)) "
                      "(focus_point 2.5 -20))"),
            std::string::npos)
      << text;
}

TEST(SenseBodyTest, OlderVersionsDropTheFieldsTheyDoNotKnow) {
  world::World w = make_test_world();
  w.time = 3;
  world::Player& p = join(w, rcss::Side::Left, 2, {0.0, 0.0}, 0.0, 12);
  p.view_quality = world::ViewQuality::Low;
  EXPECT_EQ(render(w, p),
            "(sense_body 3 (view_mode low normal) (stamina 8000 1) (speed 0 0) (head_angle 0) "
            "(kick 0) (dash 0) (turn 0) (say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0) "
            "(arm (movable 0) (expires 0) (target 0 0) (count 0)) (focus (target none) (count 0)) "
            "(tackle (expires 0) (count 0)) (collision none))");
  p.version = 7;
  EXPECT_EQ(render(w, p),
            "(sense_body 3 (view_mode low normal) (stamina 8000 1) (speed 0 0) (head_angle 0) "
            "(kick 0) (dash 0) (turn 0) (say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0))");
}

}  // namespace
}  // namespace hamr::sim::sensors
