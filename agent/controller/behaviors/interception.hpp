#pragma once

#include "agent/controller/state.hpp"
#include "rcss/params/player_type.hpp"
#include "rcss/params/server_params.hpp"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace hamr::agent::controller::behaviors {

// A ball rolling untouched: where it is after each cycle (index 0 = now),
// p(k+1) = p(k) + v(k), v(k+1) = ball_decay·v(k), as the server moves it.
// The path stops early once the ball is slower than 0.01 m/cycle (it then
// stays where it is) or leaves the pitch by more than 5 m.
class BallPath {
 public:
  BallPath(const rcss::params::ServerParams& server, const Eigen::Vector2d& position,
           const Eigen::Vector2d& velocity, int horizon);

  // The ball after `cycle` cycles (the last point for cycles past the end).
  [[nodiscard]] const Eigen::Vector2d& at(int cycle) const;
  [[nodiscard]] int horizon() const { return horizon_; }

 private:
  std::vector<Eigen::Vector2d> points_;
  int horizon_;
};

// A player running for the ball: where it is and how it moves. `reach` is
// the distance at which it controls the ball (kickable area, or the
// catchable length for a goalie in its area); `head_start` adds cycles the
// player has already had since its estimate (the estimate's age: it may be
// nearer than we think); `body_deg` unknown means no turn is charged.
struct Chaser {
  Eigen::Vector2d position{0.0, 0.0};
  Eigen::Vector2d velocity{0.0, 0.0};
  std::optional<double> body_deg;
  rcss::params::PlayerType type;
  double reach = 1.085;
  int head_start = 0;
};

// The first cycle k (0 … path.horizon()) at which `chaser` can have the
// ball of `path` within its reach, with RCSS's dash and turn model: the
// chaser drifts with its velocity (decaying by player_decay), turns first
// when the ball's point is off its body by more than its reach subtends
// (each turn rotates by maxmoment/(1 + inertia_moment·speed)), then dashes
// at full power (accel = max_dash_power·dash_power_rate·effort_max, capped
// by player_accel_max, speed capped at player_speed_max). Nothing when it
// cannot within the horizon or by `last_cycle`.
[[nodiscard]] std::optional<int> first_reach_cycle(const rcss::params::ServerParams& server,
                                                   const Chaser& chaser, const BallPath& path,
                                                   int last_cycle = 1 << 20);

// The Chaser for a player estimate of the State (ourselves, a team-mate or
// an opponent) with `type`: its reach is the type's kickable area plus
// `reach_bonus` (negative to be cautious about our own players), its head
// start the estimate's age (at most 3 cycles) plus `extra_cycles`.
[[nodiscard]] Chaser chaser_for(const rcss::params::ServerParams& server,
                                const world::PlayerEstimate& player, int now,
                                const rcss::params::PlayerType& type, double reach_bonus = 0.0,
                                int extra_cycles = 0);

// The first cycle any known opponent reaches the ball on `path` (by
// `last_cycle`), their goalie with its catchable reach when `goalie_catches`:
// nothing when none can. The opponents seen without a number and matched to
// none of the numbered estimates race too. Opponents are raced as the default type with their
// estimate's age as head start, their catching goalie with a cycle less (it
// sees a shot a cycle late); `extra_cycles` is added to every head start (a
// kick that leaves only after a first, positioning kick).
[[nodiscard]] std::optional<int> first_opponent_cycle(const rcss::params::ServerParams& server,
                                                      const State& state, const BallPath& path,
                                                      int last_cycle, bool goalie_catches,
                                                      int extra_cycles = 0);

// Distance covered by `dashes` full-power dashes from rest by `type`, each
// keeping `rate` of its power (a dash off the body keeps less: the side and
// back dash rates); the acceleration is capped at player_accel_max.
[[nodiscard]] double dash_distance(const rcss::params::ServerParams& server,
                                   const rcss::params::PlayerType& type, int dashes,
                                   double rate = 1.0);

// True when the ball on `path` rolls into our goal area: a miss there is
// a goal or a corner.
[[nodiscard]] bool rolls_into_our_goal_area(const BallPath& path);

// Their goalie's unum: the estimate marked goalie, else the opponent
// nearest their goal within 16 m; 0 when none.
[[nodiscard]] int their_goalie(const State& state);

}  // namespace hamr::agent::controller::behaviors
