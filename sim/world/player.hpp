#pragma once

#include <array>
#include <optional>

#include <Eigen/Core>

#include "rcss/side.hpp"

namespace hamr::sim::world {

// View width and quality (`change_view`).
enum class ViewWidth { Narrow, Normal, Wide };
enum class ViewQuality { High, Low };

// Yellow/red cards (`sense_body` foul block, monitor state bits).
enum class Card { None, Yellow, Red };

// The dash stored for one leg until the next step (§5.3).
struct LegDash {
  bool pending = false;
  double power = 0.0;
  double direction = 0.0;  // degrees, relative to the body
};

// Cumulative command counters, reported in sense_body and monitor frames.
struct CommandCounts {
  int kick = 0;
  int dash = 0;
  int turn = 0;
  int catch_ = 0;
  int move = 0;
  int turn_neck = 0;
  int change_view = 0;
  int say = 0;
  int tackle = 0;
  int pointto = 0;
  int attentionto = 0;
  int change_focus = 0;
};

// Monitor STATE bits (rcssserver `PlayerState` flags, §9.2).
namespace state_bits {
inline constexpr unsigned kEnabled = 0x1;
inline constexpr unsigned kKick = 0x2;
inline constexpr unsigned kKickFault = 0x4;
inline constexpr unsigned kGoalie = 0x8;
inline constexpr unsigned kCatch = 0x10;
inline constexpr unsigned kCatchFault = 0x20;
inline constexpr unsigned kBallToPlayer = 0x40;
inline constexpr unsigned kPlayerToBall = 0x80;
inline constexpr unsigned kDiscard = 0x100;
inline constexpr unsigned kLost = 0x200;
inline constexpr unsigned kBallCollide = 0x400;
inline constexpr unsigned kPlayerCollide = 0x800;
inline constexpr unsigned kTackle = 0x1000;
inline constexpr unsigned kTackleFault = 0x2000;
inline constexpr unsigned kBackPass = 0x4000;
inline constexpr unsigned kFreeKickFault = 0x8000;
inline constexpr unsigned kPostCollide = 0x10000;
inline constexpr unsigned kFoulCharged = 0x20000;
inline constexpr unsigned kYellowCard = 0x40000;
inline constexpr unsigned kRedCard = 0x80000;
inline constexpr unsigned kIllegalDefense = 0x100000;
// Bits that describe one cycle only; cleared after each monitor frame.
inline constexpr unsigned kPerCycle = kKick | kKickFault | kCatch | kCatchFault | kBallCollide |
                                      kPlayerCollide | kTackle | kTackleFault | kBackPass |
                                      kFreeKickFault | kPostCollide;
}  // namespace state_bits

// One player slot of the pitch, connected or not. Positions, velocities and
// angles are global and unmirrored; angles are radians internally. Owned by
// World; the simulation step and the command handlers mutate it, sensors
// read it.
struct Player {
  rcss::Side side = rcss::Side::Left;
  int unum = 0;              // 1…11
  bool connected = false;    // a client plays this slot
  bool goalie = false;
  int type = 0;              // heterogeneous player type id
  int version = 19;          // client protocol version

  Eigen::Vector2d pos = Eigen::Vector2d::Zero();
  Eigen::Vector2d vel = Eigen::Vector2d::Zero();
  Eigen::Vector2d accel = Eigen::Vector2d::Zero();
  double body = 0.0;          // global body direction
  double pending_body = 0.0;  // body direction after `turn`, committed at the step
  double neck = 0.0;          // neck angle relative to the body, [−90°, 90°]

  double stamina = 8000.0;
  double effort = 1.0;
  double recovery = 1.0;
  double capacity = 130600.0;

  std::array<LegDash, 2> legs;  // left, right
  bool body_command_done = false;  // the one body command of this cycle was taken
  bool turn_neck_done = false;
  bool dashed_this_cycle = false;  // for the foul-from-behind rule
  bool dashed_last_cycle = false;

  ViewWidth view_width = ViewWidth::Normal;
  ViewQuality view_quality = ViewQuality::High;
  bool synch_see = false;
  bool gaussian_see = false;
  double focus_dist = 0.0;  // change_focus (v18)
  double focus_dir = 0.0;   // radians relative to the head

  // pointto: global target while pointing.
  std::optional<Eigen::Vector2d> arm_target;
  int arm_movable_cycles = 0;
  int arm_expires_cycles = 0;

  // attentionto target, if any.
  std::optional<rcss::Side> attention_side;
  int attention_unum = 0;

  int tackle_cycles = 0;       // body commands blocked while > 0
  bool tackle_this_cycle = false;
  int foul_charged_cycles = 0;
  Card card = Card::None;
  bool sent_off = false;     // red card: out of the game, cannot reconnect
  bool substituted = false;  // a coach or trainer chose this player's type
  bool kicked_last_cycle = false;  // the `k` flag others see
  int catch_ban_cycles = 0;
  int goalie_moves = 0;            // moves since the last catch

  unsigned state = 0;  // state_bits
  bool collided_ball = false;
  bool collided_player = false;
  bool collided_post = false;

  // Hearing capacity left this cycle (§3.3).
  int hear_capacity_team = 1;
  int hear_capacity_opponent = 1;

  CommandCounts counts;

  // Global head direction.
  double head() const { return body + neck; }

  // A client plays this slot and it has not been sent off.
  [[nodiscard]] bool in_play() const { return connected && !sent_off; }
};

}  // namespace hamr::sim::world
