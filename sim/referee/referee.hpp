#pragma once

#include <memory>
#include <optional>
#include <random>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "rcss/play_mode.hpp"
#include "rcss/side.hpp"
#include "sim/referee/referee_listener.hpp"
#include "sim/referee/rule.hpp"
#include "sim/world/world.hpp"

namespace hamr::sim::referee {

// The referee of one match: runs the rules of rules/ in a fixed order on
// every event of the simulation and offers them the actions a referee takes
// (change the play mode, announce, place the ball, clear players, cards).
// Borrows the World and the listener (both must outlive it); owns its rules.
// With `coach` on and `coach_w_referee` off the referee is disabled: the
// hooks do nothing, only explicit play-mode changes are announced.
// Not thread-safe: the match thread owns it.
class Referee {
 public:
  // A referee with the default rules for `world.params`.
  Referee(world::World& world, RefereeListener& listener);
  // A referee with exactly `rules` (tests).
  Referee(world::World& world, RefereeListener& listener,
          std::vector<std::unique_ptr<Rule>> rules);
  ~Referee();
  Referee(const Referee&) = delete;
  Referee& operator=(const Referee&) = delete;

  // The rules of rcssserver in their order: time, kick-off positioning, ball
  // stuck, offside, set play (play_on transition, clearance, not taken),
  // free-kick fault, goal and out of bounds, catch, back pass, foul.
  static std::vector<std::unique_ptr<Rule>> default_rules();

  // --- events from the simulation (forwarded to every rule in order) ---
  void kick_taken(const world::Player& kicker);
  void failed_kick_taken(const world::Player& kicker);
  void tackle_taken(const world::Player& tackler, bool foul);
  void failed_tackle_taken(const world::Player& tackler, bool foul);
  void ball_caught(const world::Player& goalie);
  void ball_punched(const world::Player& goalie);
  void ball_touched(const world::Player& player);
  void analyse();

  // --- actions for rules and the simulation ---
  // Stores `mode`, tells every rule, then announces the mode string (except
  // goal_l/goal_r, announced by the goal rule as goal_l_N) and notifies the
  // listener. Also records the side that takes a set play.
  void change_play_mode(rcss::PlayMode mode);
  // Sends a referee message (§3.3) to the listener.
  void announce(std::string_view message);
  // Adds a goal for `side`, notifies score_changed and announces goal_x_N.
  void award_goal(rcss::Side side);
  // Ball at `pos` at rest; releases a held ball.
  void place_ball(const Eigen::Vector2d& pos);
  // Moves every connected player of `side` that is closer than `radius` to
  // the ball onto the circle of that radius (+ its size) around the ball.
  void clear_players_from_ball(rcss::Side side, double radius);
  // Keeps every connected player within the pitch plus margin.
  void place_players_in_field();
  // Moves players in the opponent's half (x beyond ∓player_size) to random
  // positions in their own half (half time, before kick-off).
  void place_players_in_their_field();
  // Drop ball at `pos` (truncated to the pitch): announce drop_ball, then
  // play_on.
  void drop_ball(const Eigen::Vector2d& pos);
  // A yellow card (second yellow → red) / a red card; announced and the
  // player is sent off for red.
  void yellow_card(world::Player& player);
  void red_card(world::Player& player);

  // Side that takes the current set play (kick_off_x, kick_in_x, …), if any.
  std::optional<rcss::Side> set_play_side() const { return set_play_side_; }
  // The last kick, tackle or touch of the ball, if any since the last reset.
  const world::Player* last_toucher() const { return last_toucher_; }
  bool enabled() const;

  world::World& world() { return world_; }
  const world::World& world() const { return world_; }
  std::mt19937& rng() { return world_.rng; }

 private:
  world::World& world_;
  RefereeListener& listener_;
  std::vector<std::unique_ptr<Rule>> rules_;
  std::optional<rcss::Side> set_play_side_;
  const world::Player* last_toucher_ = nullptr;
};

}  // namespace hamr::sim::referee
