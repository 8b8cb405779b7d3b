// The view a robot chooses (ChooseViewWidth), played on hamr-sim with the
// server's synch-see schedule: near a contested ball a robot sees every
// cycle, where the normal view it kept before gave it a see every second
// cycle; far from the ball it widens its view.

#include <gtest/gtest.h>

#include "rcss/geometry/angles.hpp"
#include "tests/agent/robot/sim_robots.hpp"
#include "tests/sim/physics/sim_fixture.hpp"

namespace hamr::agent::robot {
namespace {

using rcss::geometry::deg_to_rad;
using testing::noiseless_world;
using testing::RobotsOnSim;

TEST(ViewWidthTest, NearAContestedBallTheRobotSeesEveryCycle) {
  sim::world::World w = noiseless_world();
  sim::testing::place(w, rcss::Side::Left, 6, {-10.0, 0.0}, 0.0);
  sim::testing::place(w, rcss::Side::Left, 9, {-45.0, 20.0}, 0.0);
  // Their player on the ball 6 m in front of 6 holds still.
  sim::testing::place(w, rcss::Side::Right, 7, {-3.5, 0.0}, deg_to_rad(180.0));
  w.ball.pos = {-4.0, 0.0};
  RobotsOnSim robots(std::move(w), {6, 9});
  robots.play(2);
  const int six_before = robots.sees(6);
  const int nine_before = robots.sees(9);
  // While 6 closes in on the ball (it takes him more than 6 cycles).
  robots.play(6);
  EXPECT_EQ(robots.world().player(rcss::Side::Left, 6).view_width, sim::world::ViewWidth::Narrow);
  EXPECT_EQ(robots.sees(6) - six_before, 6) << "a see every cycle";
  // 9, 40 m from the ball, sees the whole of it wide, every third cycle.
  EXPECT_EQ(robots.world().player(rcss::Side::Left, 9).view_width, sim::world::ViewWidth::Wide);
  EXPECT_LE(robots.sees(9) - nine_before, 3);
}

}  // namespace
}  // namespace hamr::agent::robot
