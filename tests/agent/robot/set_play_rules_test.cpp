// The set-play rules that hang on who touched the ball, played by whole
// robots on hamr-sim's simulation core and judged by its referee (the
// rules of rcssserver's FreeKickRef and CatchRef): a set play's taker who
// dashes and touches the ball again before anyone else has is called for a
// free-kick fault, and a goalie catching a ball a team-mate kicked last for
// a back pass. Against HELIOS base HAMR gave away 1–3 such free kicks a
// game in its own half, and about a third of them became goals (issue 15).

#include <algorithm>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "agent/robot/hamr_layers.hpp"
#include "agent/robot/robot.hpp"
#include "rcss/geometry/angles.hpp"
#include "rcss/play_mode.hpp"
#include "sim/physics/simulator.hpp"
#include "tests/agent/robot/sim_robots.hpp"
#include "tests/agent/world/sim_messages.hpp"
#include "tests/sim/physics/sim_fixture.hpp"

namespace hamr::agent::robot {
namespace {

using rcss::geometry::deg_to_rad;

// Left-team HAMR robots on a noiseless simulator against idle opponents,
// every see complete (the far lengths beyond the pitch).
class RobotsOnSim {
 public:
  RobotsOnSim(sim::world::World world, const std::vector<int>& robots)
      : world_(std::move(world)), sim_(world_, listener_), unums_(robots) {
    for (const int unum : unums_) {
      RobotConfig config;
      config.team = world_.team(rcss::Side::Left).name;
      config.goalie = unum == 1;
      auto robot = std::make_unique<Robot>(
          config, std::make_unique<HamrLayers>(world_.params, world_.player_types.front()),
          telemetry_);
      robot->absorb(world::testing::parse("(init l " + std::to_string(unum) + " " +
                                          std::string(rcss::to_string(world_.play_mode)) + ")"));
      robots_.push_back(std::move(robot));
    }
  }

  // One cycle: every robot decides on this cycle's messages, its commands
  // are executed, the world steps. Returns what the referee said.
  std::vector<std::string> cycle() {
    const std::vector<std::string> heard = std::move(listener_.messages);
    listener_.messages.clear();
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      sim::world::Player& me = world_.player(rcss::Side::Left, unums_[i]);
      testing::execute(sim_, me, testing::decide(*robots_[i], world_, me, heard));
    }
    sim_.step();
    return listener_.messages;
  }

  // Plays up to `cycles` cycles; every referee message in order.
  std::vector<std::string> play(int cycles) {
    std::vector<std::string> said;
    for (int c = 0; c < cycles && !::testing::Test::HasFatalFailure(); ++c) {
      for (const std::string& message : cycle()) {
        said.push_back(message);
      }
    }
    return said;
  }

  sim::physics::Simulator& sim() { return sim_; }
  sim::world::World& world() { return world_; }

 private:
  sim::world::World world_;
  sim::testing::RecordingListener listener_;
  sim::physics::Simulator sim_;
  std::vector<int> unums_;
  std::ostringstream telemetry_out_;
  telemetry::Telemetry telemetry_{telemetry_out_, "set-play-rules"};
  std::vector<std::unique_ptr<Robot>> robots_;
};

sim::world::World noiseless_world() {
  sim::world::World w = sim::testing::make_test_world(sim::testing::noiseless_params(), 1, 3);
  rcss::params::PlayerType& type = w.player_types.front();
  for (double* far : {&type.unum_far_length, &type.unum_too_far_length, &type.ball_vel_far_length,
                      &type.ball_vel_too_far_length, &type.flag_chg_far_length,
                      &type.flag_chg_too_far_length}) {
    *far = 500.0;
  }
  sim::testing::place(w, rcss::Side::Right, 1, {50.0, 0.0}, deg_to_rad(180.0), true);
  sim::testing::place(w, rcss::Side::Right, 2, {25.0, -10.0}, deg_to_rad(180.0));
  sim::testing::place(w, rcss::Side::Right, 4, {25.0, 10.0}, deg_to_rad(180.0));
  w.time = 300;
  w.play_mode = rcss::PlayMode::PlayOn;
  return w;
}

bool contains(const std::vector<std::string>& said, const std::string& message) {
  return std::find(said.begin(), said.end(), message) != said.end();
}

// Our free kick near the touch line in our half, the taker the only robot
// near the ball, its team-mate 10 m behind it: before, the taker went after
// the ball it had kicked, as the team's fastest, and touched it again
// (free_kick_fault_l). Now it leaves the ball to the team-mate.
TEST(SetPlayRulesTest, TheTakerDoesNotTouchTheBallAgainBeforeAnotherPlayerHas) {
  sim::world::World w = noiseless_world();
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
  robots.cycle();
  robots.sim().kick(robots.world().player(rcss::Side::Left, 4), 60.0, 0.0);
  const std::vector<std::string> said = robots.play(60);
  EXPECT_FALSE(contains(said, "back_pass_l"));
  EXPECT_GT(robots.world().player(rcss::Side::Left, 1).counts.kick, 0)
      << "the goalie never played the ball";
}

}  // namespace
}  // namespace hamr::agent::robot
