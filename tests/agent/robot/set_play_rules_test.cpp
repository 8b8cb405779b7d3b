// The set-play rules that hang on who touched the ball, played by whole
// robots on hamr-sim's simulation core and judged by its referee (the
// rules of rcssserver's FreeKickRef and CatchRef): a set play's taker who
// dashes and touches the ball again before anyone else has is called for a
// free-kick fault, and a goalie catching a ball a team-mate kicked last for
// a back pass. Against HELIOS base HAMR gave away 1–3 such free kicks a
// game in its own half, and about a third of them became goals (issue 15).

#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "rcss/geometry/angles.hpp"
#include "rcss/play_mode.hpp"
#include "tests/agent/robot/sim_robots.hpp"
#include "tests/sim/physics/sim_fixture.hpp"

namespace hamr::agent::robot {
namespace {

using rcss::geometry::deg_to_rad;

using testing::noiseless_world;
using testing::RobotsOnSim;

bool contains(const std::vector<std::string>& said, const std::string& message) {
  return std::find(said.begin(), said.end(), message) != said.end();
}

// Our free kick near the touch line in our half, the taker the only robot
// near the ball, its team-mate 10 m behind it: before, the taker went after
// the ball it had kicked, as the team's fastest, and touched it again
// (free_kick_fault_l). Now it leaves the ball to the team-mate.
TEST(SetPlayRulesTest, TheTakerDoesNotTouchTheBallAgainBeforeAnotherPlayerHas) {
  sim::world::World w = noiseless_world();
  sim::testing::place(w, rcss::Side::Right, 2, {25.0, -10.0}, deg_to_rad(180.0));
  sim::testing::place(w, rcss::Side::Right, 4, {25.0, 10.0}, deg_to_rad(180.0));
  sim::testing::place(w, rcss::Side::Left, 1, {-50.0, 0.0}, 0.0, true);
  sim::testing::place(w, rcss::Side::Left, 6, {-20.5, -25.0}, deg_to_rad(0.0));
  sim::testing::place(w, rcss::Side::Left, 9, {-30.0, -15.0}, deg_to_rad(-90.0));
  sim::testing::place(w, rcss::Side::Right, 7, {0.0, -5.0}, deg_to_rad(180.0));
  sim::testing::place(w, rcss::Side::Right, 3, {-20.0, -12.0}, deg_to_rad(-90.0));
  w.ball.pos = {-20.0, -25.0};
  RobotsOnSim robots(std::move(w), {1, 6, 9});
  robots.sim().change_play_mode(rcss::PlayMode::FreeKickL);
  const std::vector<std::string> said = robots.play(150);
  ASSERT_TRUE(contains(said, "play_on")) << "the free kick was never taken";
  EXPECT_FALSE(contains(said, "free_kick_fault_l"));
  EXPECT_GT(robots.world().player(rcss::Side::Left, 9).counts.kick, 0)
      << "the team-mate did not take the ball over";
}

// A team-mate plays the ball back to our goalie, wide of the goal: before,
// the goalie caught it (back_pass_l, an indirect free kick for them in our
// box); now it plays the ball with its feet.
TEST(SetPlayRulesTest, TheGoalieDoesNotCatchATeamMatesBackPass) {
  sim::world::World w = noiseless_world();
  sim::testing::place(w, rcss::Side::Left, 1, {-47.0, -7.0}, deg_to_rad(45.0), true);
  sim::world::Player& mate =
      sim::testing::place(w, rcss::Side::Left, 4, {-38.0, 0.0}, deg_to_rad(-135.0));
  sim::testing::place(w, rcss::Side::Right, 9, {-20.0, 10.0}, deg_to_rad(180.0));
  w.ball.pos = mate.pos + Eigen::Vector2d(-0.4, -0.4);
  RobotsOnSim robots(std::move(w), {1});
  // The goalie takes the view it wants before the kick.
  robots.play(3);
  robots.sim().kick(robots.world().player(rcss::Side::Left, 4), 60.0, 0.0);
  const std::vector<std::string> said = robots.play(60);
  EXPECT_FALSE(contains(said, "back_pass_l"));
  EXPECT_GT(robots.world().player(rcss::Side::Left, 1).counts.kick, 0)
      << "the goalie never played the ball";
}

}  // namespace
}  // namespace hamr::agent::robot
