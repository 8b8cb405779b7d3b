#pragma once

#include <string_view>

#include "rcss/play_mode.hpp"
#include "rcss/side.hpp"

namespace hamr::sim::referee {

// Where the referee's (and the simulation's) announcements go. The match
// server implements it: `announce` becomes `(hear T referee MSG)` to every
// client and a `(referee MSG)` text-log line; the other calls feed monitors,
// game logs and `change_player_type` broadcasts. Called synchronously on the
// thread that runs the simulation, while the World is in the announced state.
class RefereeListener {
 public:
  virtual ~RefereeListener() = default;

  // A referee message exactly as players hear it (§3.3): a play-mode string,
  // goal_l_N, half_time, time_up, yellow_card_l_5, goalie_catch_ball_r, …
  virtual void announce(std::string_view message) = 0;
  // The play mode changed (already stored in the World).
  virtual void play_mode_changed(rcss::PlayMode mode) = 0;
  // A team's score or penalty tally changed.
  virtual void score_changed() = 0;
  // A player got a new type (automatic assignment at the first kick-off or
  // a substitution).
  virtual void player_type_changed(rcss::Side side, int unum, int type) = 0;
};

// A listener that drops everything (benchmarks, tests that do not care).
class NullRefereeListener final : public RefereeListener {
 public:
  void announce(std::string_view) override {}
  void play_mode_changed(rcss::PlayMode) override {}
  void score_changed() override {}
  void player_type_changed(rcss::Side, int, int) override {}
};

}  // namespace hamr::sim::referee
