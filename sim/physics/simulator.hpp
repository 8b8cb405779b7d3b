#pragma once

#include <optional>
#include <string_view>

#include <tl/expected.hpp>

#include "rcss/play_mode.hpp"
#include "rcss/side.hpp"
#include "sim/physics/command_result.hpp"
#include "sim/referee/referee.hpp"
#include "sim/referee/referee_listener.hpp"
#include "sim/world/player.hpp"
#include "sim/world/world.hpp"

namespace hamr::sim::physics {

// One leg's part of a bipedal `(dash (l P D) (r P D))`.
struct LegDashCommand {
  double power = 0.0;
  double direction = 0.0;  // degrees relative to the body
};

// The simulation core of hamr-sim without I/O: the effect of every player
// command (applied on receipt, as rcssserver does) and the per-cycle step of
// §5.1 with its referee. Borrows the World (which must outlive it) and owns
// the Referee. Player commands take the player's slot; a disconnected or
// sent-off player's commands are ignored. All angles given in degrees, all
// positions in the client's own frame where the protocol says so (move).
// Not thread-safe: one match thread drives it.
class Simulator {
 public:
  Simulator(world::World& world, referee::RefereeListener& listener);

  // --- player commands (§2). Body commands (dash, turn, kick, tackle,
  // catch, move) share one slot per cycle: a second one, or any while the
  // player is tackling or foul-charged, is ignored. ---

  // `(dash POWER [DIR])`: both legs store the clamped power/direction; the
  // effect (stamina, acceleration) happens at the next step.
  CommandResult dash(world::Player& player, double power, double direction = 0.0);
  // `(dash (l P D) (r P D))` with either leg optional (at least one given).
  CommandResult dash_legs(world::Player& player, std::optional<LegDashCommand> left,
                          std::optional<LegDashCommand> right);
  // `(turn MOMENT)`: changes the pending body angle (committed at the step).
  CommandResult turn(world::Player& player, double moment);
  // `(turn_neck MOMENT)`: own slot, immediate, neck kept within the limits.
  CommandResult turn_neck(world::Player& player, double moment);
  // `(kick POWER DIR)`: accelerates a kickable ball now; otherwise a kick fault.
  CommandResult kick(world::Player& player, double power, double direction);
  // `(tackle DIR [FOUL])` (v12+ model): freezes the player for tackle_cycles.
  CommandResult tackle(world::Player& player, double direction, bool foul);
  // `(catch DIR)`: goalie only, play_on only, not within catch_ban_cycle.
  CommandResult catch_ball(world::Player& player, double direction);
  // `(move X Y)` in the player's own frame (mirrored for the right team).
  // Allowed in before_kick_off, goal_l/r and for the goalie holding the ball
  // during its free kick (error too_many_moves after goalie_max_moves);
  // warning moving_to_opponent_field before kick-off with X ≥ −size.
  CommandResult move(world::Player& player, double x, double y);
  // `(change_view WIDTH [QUALITY])`; low quality is refused (ignored)
  // while the player is in synch-see mode.
  CommandResult change_view(world::Player& player, world::ViewWidth width,
                            world::ViewQuality quality = world::ViewQuality::High);
  // `(pointto DIST DIR)` (DIR relative to the head) / `(pointto off)`;
  // ignored while the arm is banned (point_to_ban).
  CommandResult pointto(world::Player& player, double dist, double direction);
  CommandResult pointto_off(world::Player& player);
  // `(attentionto SIDE UNUM)` (the caller resolves our/opp/name to a side);
  // invalid targets (self, unconnected) are ignored. `(attentionto off)`.
  CommandResult attentionto(world::Player& player, rcss::Side side, int unum);
  CommandResult attentionto_off(world::Player& player);
  // `(change_focus DIST_MOMENT DIR_MOMENT)`.
  CommandResult change_focus(world::Player& player, double dist_moment, double dir_moment);
  // `(say MSG)` bookkeeping after the caller validated the message:
  // the player's and its team's say counters.
  CommandResult say(world::Player& player);

  // --- the match ---

  // One simulation step (§5.1).
  void step();
  // The kick-off procedure (trainer start, dispstart, auto mode): for a
  // normal half recovers every player; centres the ball; at the very first
  // kick-off assigns player types (§5.12.3); kick_off_l or kick_off_r
  // according to the half. Does nothing unless the clock is at a half's start.
  void kick_off();
  // Trainer `(recover)`: every connected player fully recovered.
  void recover();
  // Trainer/monitor `(change_mode MODE)`.
  void change_play_mode(rcss::PlayMode mode);
  // Trainer `(move (ball) X Y [VX VY])`: global position, velocity, accel 0.
  void move_ball(const Eigen::Vector2d& pos, const Eigen::Vector2d& vel);
  // Trainer `(move (player …) X Y [DIR [VX VY]])` / monitor dispplayer:
  // global position, optional body angle (degrees) and velocity, then
  // collisions are resolved.
  void move_player(world::Player& player, const Eigen::Vector2d& pos,
                   std::optional<double> body_deg, std::optional<Eigen::Vector2d> vel);
  // Changes the type of `side`/`unum` to `type`. With `enforce_limits`
  // (online coach) the limits of §5.12.2 apply, checked in rcssserver's
  // order; the trainer skips them. On success the player is fully
  // recovered, its card cleared and the listener told. Errors (rcssserver's
  // tokens, sent as warnings except out_of_range_player_type):
  // cannot_sub_while_playon, cannot_sub_while_penalty_shootouts,
  // no_subs_left, out_of_range_player_type, no_left_of_that_type,
  // no_such_player, max_of_that_type_on_field.
  [[nodiscard]] tl::expected<void, std::string_view> substitute(rcss::Side side, int unum,
                                                                int type, bool enforce_limits);
  // Online coach / trainer `(change_player_type … goalie)` (v16+): makes
  // the player its team's goalie. The caller broadcasts the change. Errors:
  // cannot_change_goalie_while_playon (online coach only), goalie_already_exists,
  // no_such_player.
  [[nodiscard]] tl::expected<void, std::string_view> make_goalie(rcss::Side side, int unum,
                                                                 bool enforce_limits);
  // Resolves overlapping objects (§5.9) right now.
  void resolve_collisions();
  // Ends the cycle whose step monitors, logs and sensors have read: clears
  // the per-cycle state bits (kick, tackle, catch, faults, collisions — kept
  // while a tackle or foul charge lasts) and the kick flag. Happens by
  // itself before the first command or step that follows a step, so the
  // bits stay visible from the end of a step until the next cycle's first
  // command; calling it explicitly only clears them earlier.
  void finish_cycle();

  referee::Referee& referee() { return referee_; }
  world::World& world() { return world_; }
  const world::World& world() const { return world_; }

 private:
  // Clears the last step's per-cycle bits once, before this cycle's first
  // command or step.
  void open_cycle();
  bool body_slot_free(const world::Player& player) const;
  void apply_dash(world::Player& player);
  void move_objects();
  void move_object(Eigen::Vector2d& pos, Eigen::Vector2d& vel, Eigen::Vector2d& accel,
                   double size, double accel_max, double speed_max, double rand, double decay,
                   bool* hit_post);
  void assign_player_types();
  bool is_active(const world::Player& player) const;

  world::World& world_;
  referee::Referee referee_;
  bool cycle_open_ = true;  // false from the end of a step to the next command
};

}  // namespace hamr::sim::physics
