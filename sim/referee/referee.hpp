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

  // The rules in rcssserver's order: time, ball stuck, kick-off
  // positioning, offside, free-kick fault, set-play clearance, play_on
  // transition, set play not taken, goal, out of bounds, back pass, catch,
  // foul, illegal defense, penalty shoot-out.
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
  // Moves every connected player of `side` (both sides if empty) that is
  // closer than the clearance distance (+ its size) to the ball onto that
  // circle, kept within the pitch margin (rcssserver clearPlayersFromBall):
  // 5.5 m for illegal defense, back pass and fouls in a penalty area, else
  // 9.15 m.
  void clear_players_from_ball(std::optional<rcss::Side> side);
  // Keeps every connected player within the pitch plus margin.
  void place_players_in_field();
  // Moves players in the opponent's half back into their own: onto
  // x = ∓player_size during a kick-off with forbid_kick_off_offside, else to
  // a random point of their half; players of the side not kicking off are
  // kept out of the centre circle.
  void place_players_in_their_field();
  // Drop ball at `pos` (truncated to the pitch, out of the penalty areas):
  // drop_ball, players cleared, then play_on.
  void drop_ball(const Eigen::Vector2d& pos);
  // Free kick for `side` at `pos` (truncated, out of the opponent's penalty
  // area), goal kick for `side` on the goal-area corner nearest `pos`,
  // kick-in for `side` at `pos`, corner kick for `side` on `pos`'s half.
  void award_free_kick(rcss::Side side, const Eigen::Vector2d& pos);
  void award_goal_kick(rcss::Side side, const Eigen::Vector2d& pos);
  void award_kick_in(rcss::Side side, const Eigen::Vector2d& pos);
  void award_corner_kick(rcss::Side side, const Eigen::Vector2d& pos);
  // Places the ball at `pos` and switches to `mode` (no switch to play_on or
  // drop_ball while a penalty shoot-out runs).
  void place_ball_and_change_mode(rcss::PlayMode mode, const Eigen::Vector2d& pos);
  // A yellow card (second yellow → red) / a red card; announced and the
  // player is sent off for red.
  void yellow_card(world::Player& player);
  void red_card(world::Player& player);

  // Counts a penalty of the shoot-out for `side` as scored or missed and
  // notifies score_changed.
  void record_penalty(rcss::Side side, bool scored);
  // Tells the listener that `player` has a new type.
  void player_type_changed(const world::Player& player);

  // Side that takes the current set play (kick_off_x, kick_in_x, …), if any.
  std::optional<rcss::Side> set_play_side() const { return set_play_side_; }
  // Sets it where a placement decides it without a mode change (the kick-off
  // side at half time, the conceding side after a goal).
  void set_set_play_side(std::optional<rcss::Side> side) { set_play_side_ = side; }
  bool enabled() const;

  world::World& world() { return world_; }
  const world::World& world() const { return world_; }
  std::mt19937& rng() { return world_.rng; }

 private:
  world::World& world_;
  RefereeListener& listener_;
  std::vector<std::unique_ptr<Rule>> rules_;
  std::optional<rcss::Side> set_play_side_ = rcss::Side::Left;  // rcssserver starts with left
};

}  // namespace hamr::sim::referee
