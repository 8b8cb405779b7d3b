#pragma once

#include "rcss/play_mode.hpp"
#include "sim/world/player.hpp"

namespace hamr::sim::referee {

class Referee;

// One rule of the game (rcssserver's Referee subclasses, one per file in
// rules/). The Referee owns its rules and calls every hook of every rule in
// a fixed order; a rule keeps whatever state it needs between calls and acts
// through the Referee (play mode changes, announcements, placements). The
// hooks have no effect by default. Not thread-safe (one match thread).
class Rule {
 public:
  virtual ~Rule() = default;

  // A kick command moved the ball (accel already added to the ball).
  virtual void on_kick(Referee&, const world::Player& /*kicker*/) {}
  // A kick command found the ball out of reach.
  virtual void on_failed_kick(Referee&, const world::Player& /*kicker*/) {}
  // A tackle succeeded; `foul` when it was an intentional foul on a player
  // who had the ball kickable.
  virtual void on_tackle(Referee&, const world::Player& /*tackler*/, bool /*foul*/) {}
  // A tackle failed.
  virtual void on_failed_tackle(Referee&, const world::Player& /*tackler*/, bool /*foul*/) {}
  // A goalie caught the ball (ball now held).
  virtual void on_catch(Referee&, const world::Player& /*goalie*/) {}
  // A goalie's catch failed by chance and punched the ball.
  virtual void on_punch(Referee&, const world::Player& /*goalie*/) {}
  // A player touched (collided with, caught or punched) the ball.
  virtual void on_touch(Referee&, const world::Player& /*player*/) {}
  // Once per step after the movement (and in before_kick_off).
  virtual void analyse(Referee&) {}
  // The play mode just changed to `mode`.
  virtual void on_play_mode_change(Referee&, rcss::PlayMode /*mode*/) {}
};

}  // namespace hamr::sim::referee
