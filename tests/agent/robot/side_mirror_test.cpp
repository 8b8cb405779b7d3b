// Issue 11's A/A test at the robot: the side a team plays on must not change
// what it does. The same robots play as the left team in a simulated world
// and as the right team in its point mirror (tests/sim/world/mirrored_world.hpp),
// each on the simulator's own sensor messages: the two teams must send the
// same commands every cycle (both work in their team frame), through the
// kick-offs, a free kick and open play.

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "agent/robot/robot.hpp"
#include "rcss/geometry/angles.hpp"
#include "rcss/play_mode.hpp"
#include "sim/physics/simulator.hpp"
#include "tests/agent/robot/sim_robots.hpp"
#include "tests/agent/world/sim_messages.hpp"
#include "tests/sim/physics/sim_fixture.hpp"
#include "tests/sim/world/mirrored_world.hpp"

namespace hamr::agent::robot {
namespace {

using rcss::geometry::deg_to_rad;

constexpr int kRobots[] = {1, 4, 6, 9, 10};

// `mode` with the side it names swapped (kick_off_l ↔ kick_off_r).
rcss::PlayMode mirrored_mode(rcss::PlayMode mode) {
  std::string name(rcss::to_string(mode));
  if (name.ends_with("_l")) {
    name.back() = 'r';
  } else if (name.ends_with("_r")) {
    name.back() = 'l';
  }
  return rcss::play_mode_from_string(name).value_or(mode);
}

// The words and numbers of a robot's commands, say texts as one word.
std::vector<std::string> tokens(const std::string& commands) {
  std::vector<std::string> out;
  std::string token;
  bool quoted = false;
  for (const char c : commands) {
    if (c == '"') {
      quoted = !quoted;
    }
    if (!quoted && (c == ' ' || c == '(' || c == ')')) {
      if (!token.empty()) {
        out.push_back(token);
      }
      token.clear();
      continue;
    }
    token += c;
  }
  return out;
}

// The two teams' commands agree: the same commands with the same words, and
// numbers equal to 1e-6 relative or 0.01 absolute (the mirror world's
// angles differ from the world's in the last bits: a turn of
// 68.124359281185 there is 68.12435928118501 here; and self-localisation
// from the two sides' truncated sees can differ by a few 1e-5 m, which a
// goalie turning to a spot 2 m away shows as 1e-3°, far below any
// actuator noise).
::testing::AssertionResult same_commands(const std::vector<std::string>& left,
                                         const std::vector<std::string>& right) {
  bool same = left.size() == right.size();
  for (std::size_t i = 0; same && i < left.size(); ++i) {
    const std::vector<std::string> a = tokens(left[i]);
    const std::vector<std::string> b = tokens(right[i]);
    same = a.size() == b.size();
    for (std::size_t k = 0; same && k < a.size(); ++k) {
      char* end_a = nullptr;
      char* end_b = nullptr;
      const double x = std::strtod(a[k].c_str(), &end_a);
      const double y = std::strtod(b[k].c_str(), &end_b);
      const bool numbers = *end_a == '\0' && *end_b == '\0' && !a[k].empty() && !b[k].empty();
      same = numbers ? std::fabs(x - y) <= std::max(1e-6 * std::fabs(x), 0.01) : a[k] == b[k];
    }
  }
  if (same) {
    return ::testing::AssertionSuccess();
  }
  auto failure = ::testing::AssertionFailure() << "left team:";
  for (const std::string& line : left) {
    failure << "\n  " << line;
  }
  failure << "\nright team:";
  for (const std::string& line : right) {
    failure << "\n  " << line;
  }
  return failure;
}

// `message` from the referee as the other side hears it in the mirror
// world: kick_off_l ↔ kick_off_r, goal_l_2 ↔ goal_r_2.
std::string mirrored_announcement(const std::string& message) {
  if (const auto mode = rcss::play_mode_from_string(message)) {
    return std::string(rcss::to_string(mirrored_mode(*mode)));
  }
  std::string out = message;
  if (out.starts_with("goal_l_")) {
    out[5] = 'r';
  } else if (out.starts_with("goal_r_")) {
    out[5] = 'l';
  }
  return out;
}

// The same HAMR robots twice: as the left team in a simulated world, and
// as the right team in that world's mirror, taken afresh for every decision
// (so only one step's rounding separates the two, never an accumulated
// drift). Each cycle every robot of each team senses, hears the referee,
// sees and decides; the left robots' commands are executed, then the world
// steps.
class MirroredTeams {
 public:
  explicit MirroredTeams(sim::world::World world)
      : world_(std::move(world)), sim_(world_, listener_) {
    for (const rcss::Side side : {rcss::Side::Left, rcss::Side::Right}) {
      for (const int unum : kRobots) {
        (side == rcss::Side::Left ? left_ : right_)
            .push_back(testing::hamr_robot(world_, side, unum, telemetry_));
      }
    }
  }

  // The referee starts `mode` (named for the left team's world).
  void change_play_mode(rcss::PlayMode mode) { sim_.change_play_mode(mode); }

  struct Commands {
    std::vector<std::string> left;
    std::vector<std::string> right;
  };
  // One cycle; the commands of each team, one line per robot.
  Commands cycle() {
    Commands sent;
    const std::vector<std::string> heard = std::move(listener_.messages);
    listener_.messages.clear();
    std::vector<std::string> mirrored_heard;
    for (const std::string& message : heard) {
      mirrored_heard.push_back(mirrored_announcement(message));
    }
    for (std::size_t i = 0; i < std::size(kRobots); ++i) {
      sim::world::World mirror = sim::testing::mirrored(world_);
      const std::string right = testing::decide(
          *right_[i], mirror, mirror.player(rcss::Side::Right, kRobots[i]), mirrored_heard);
      sim::world::Player& me = world_.player(rcss::Side::Left, kRobots[i]);
      const std::string left = testing::decide(*left_[i], world_, me, heard);
      testing::execute(sim_, me, left);
      sent.left.push_back(std::to_string(kRobots[i]) + ": " + left);
      sent.right.push_back(std::to_string(kRobots[i]) + ": " + right);
    }
    sim_.step();
    return sent;
  }

  const sim::world::World& world() const { return world_; }

 private:
  sim::world::World world_;
  sim::testing::RecordingListener listener_;
  sim::physics::Simulator sim_;
  std::ostringstream telemetry_out_;
  telemetry::Telemetry telemetry_{telemetry_out_, "mirror"};
  std::vector<std::unique_ptr<Robot>> left_;
  std::vector<std::unique_ptr<Robot>> right_;
};

// Five robots of the left team against four idle opponents before the
// kick-off, every random source off: no physics noise, and no information
// dropped from a see with distance (the far lengths are beyond the pitch).
sim::world::World before_kick_off() {
  sim::world::World w = sim::testing::make_test_world(sim::testing::noiseless_params(), 1, 3);
  rcss::params::PlayerType& type = w.player_types.front();
  for (double* far : {&type.unum_far_length, &type.unum_too_far_length, &type.ball_vel_far_length,
                      &type.ball_vel_too_far_length, &type.flag_chg_far_length,
                      &type.flag_chg_too_far_length}) {
    *far = 500.0;
  }
  for (const int unum : kRobots) {
    sim::testing::place(w, rcss::Side::Left, unum, {-3.0 * unum, -37.0}, 0.0, unum == 1);
  }
  sim::testing::place(w, rcss::Side::Right, 1, {50.0, 1.5}, deg_to_rad(180.0), true);
  sim::testing::place(w, rcss::Side::Right, 3, {14.0, -6.0}, deg_to_rad(170.0));
  sim::testing::place(w, rcss::Side::Right, 7, {22.0, 12.0}, deg_to_rad(-150.0));
  sim::testing::place(w, rcss::Side::Right, 11, {12.0, 20.0}, deg_to_rad(-130.0));
  w.play_mode = rcss::PlayMode::BeforeKickOff;
  return w;
}

// The same players spread over our half, the ball near our box.
sim::world::World ball_in_our_half() {
  sim::world::World w = before_kick_off();
  const Eigen::Vector2d spots[] = {{-50.0, 0.0}, {-36.0, 8.0}, {-30.0, -12.0}, {-15.0, 3.0},
                                   {-8.0, 18.0}};
  for (std::size_t i = 0; i < std::size(kRobots); ++i) {
    sim::world::Player& p = w.player(rcss::Side::Left, kRobots[i]);
    p.pos = spots[i];
    p.body = p.pending_body = deg_to_rad(20.0 * static_cast<double>(i) - 30.0);
  }
  w.player(rcss::Side::Right, 11).pos = {-24.0, 15.0};
  w.ball.pos = {-27.0, 9.0};
  w.time = 700;
  w.play_mode = rcss::PlayMode::PlayOn;
  return w;
}

// Plays the left team in `world` and the right team in its mirror for
// `cycles`, the referee announcing `mode` (named for the left team's world)
// before cycle `mode_at`, and expects the same commands every cycle.
// Returns the body commands the left team sent, to show it played.
//
// A scenario is as long as the two worlds stay exact mirrors to the robots:
// sense_body truncates the speed direction, and a robot dashing along its
// body with its neck at a whole angle sees exactly that angle, which the
// mirror's last-bit rounding (angles + 180°) truncates either way; from
// there the two sides part by a degree (seen in the free kick after 7
// cycles, after 5 since the robots choose their view: the goalie's neck
// then comes to 1° of the ball, TurnNeckToObject's threshold, and one side
// turns it while the other aligns it with the body; in open play after 5
// since the chase's omni-dashes, at the kick-off after 14).
int play_mirrored(const sim::world::World& world, rcss::PlayMode mode, int mode_at, int cycles) {
  MirroredTeams teams(world);
  int body_commands = 0;
  for (int c = 0; c < cycles; ++c) {
    if (c == mode_at) {
      teams.change_play_mode(mode);
    }
    const MirroredTeams::Commands sent = teams.cycle();
    EXPECT_TRUE(same_commands(sent.left, sent.right))
        << "cycle " << c << " (time " << teams.world().time << ")";
    if (::testing::Test::HasFailure()) {
      break;
    }
    for (const std::string& line : sent.left) {
      const bool body = line.find("(dash") != std::string::npos ||
                        line.find("(turn ") != std::string::npos ||
                        line.find("(kick") != std::string::npos ||
                        line.find("(move") != std::string::npos;
      body_commands += body ? 1 : 0;
    }
  }
  return body_commands;
}

// Issue 11: before kick-off the left team took itself for the kicker and
// chose its taker then, off the pitch; at kick_off_l that taker (robot 4,
// 38 m from the ball once in formation) ran for the ball, where the right
// team at kick_off_r sent its nearest robot (9).
TEST(SideMirrorTest, BothSidesTakeTheirKickOffAlike) {
  EXPECT_GT(play_mirrored(before_kick_off(), rcss::PlayMode::KickOffL, 3, 14), 10);
}

TEST(SideMirrorTest, BothSidesDefendTheOpponentsKickOffAlike) {
  EXPECT_GT(play_mirrored(before_kick_off(), rcss::PlayMode::KickOffR, 3, 40), 5);
}

TEST(SideMirrorTest, BothSidesDefendAFreeKickInTheirHalfAlike) {
  EXPECT_GT(play_mirrored(ball_in_our_half(), rcss::PlayMode::FreeKickR, 0, 5), 5);
}

TEST(SideMirrorTest, BothSidesPlayOnAlike) {
  EXPECT_GT(play_mirrored(ball_in_our_half(), rcss::PlayMode::PlayOn, 0, 5), 4);
}

}  // namespace
}  // namespace hamr::agent::robot
