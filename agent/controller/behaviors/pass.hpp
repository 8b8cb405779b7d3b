#pragma once

#include "agent/controller/behaviors/kick_planner.hpp"
#include "agent/controller/behaviors/soccer_behavior.hpp"

#include <vector>

namespace hamr::agent::controller::behaviors {

// What a pass behavior chose: the receiver and where the ball goes.
struct PassChoice {
  int receiver = 0;
  Eigen::Vector2d point{0.0, 0.0};
  // The speed the ball should still have at `point`.
  double end_speed = 0.0;
  // Cycles from now until the receiver has the ball, by the race (the kick
  // sequence's first kicks included).
  int received = 0;
  double utility = 0.0;
};

// The common part of DirectPass, LeadingPass and ThroughPass: for every
// known team-mate within 35 m who is not offside, the subclass names the
// points the ball may be played to (receive_points). The ball is kicked (one
// or two kicks, KickPlanner) to arrive there at the subclass's end speed, or
// 0.6 or 1.2 m/cycle faster (a faster ball gives the opponents on its path
// fewer cycles), and each pass is raced on the ball's path
// (first_reach_cycle): the receiver (default type, reach 0.2 m short of the
// kickable area) against every opponent (with the age of its estimate as a
// head start). A ball faster than 2.5 m/cycle when the receiver gets to it
// is no pass (he could not control it). The margin is the cycles the
// receiver gets there before the first opponent (4 or more = safe); a
// faster speed is tried only while the receiver is not safely first
// (of a point's speeds the slowest where the receiver is first, else the
// best margin). The pass is rated
// base + 0.25·ramp(margin, 0, 4) + 0.25·ramp(gain in x of the point, −10 m,
// 20 m), ×0.3 when an opponent gets there first, with him or a single cycle
// after him, +0.1 for the Play's preferred ball handler. Passes whose ball
// would roll into our own goal area are never made. Declines when the ball
// is not kickable.
class Pass : public SoccerBehavior {
 public:
  Pass(std::string name, const BodyModel& model, double base_utility, double end_speed);

  // The Play's preferred ball handler (0 = none).
  void set_preferred(int unum) { preferred_ = unum; }
  // The best pass now, or nothing.
  [[nodiscard]] std::optional<PassChoice> choose(const State& state) const;

 protected:
  // Where a pass to a team-mate at `mate` may go; none to skip him.
  [[nodiscard]] virtual std::vector<Eigen::Vector2d> receive_points(
      const State& state, const Eigen::Vector2d& mate) const = 0;

  Vote do_gen_action(const State& state) final;

 private:
  // The race for a pass: the margin (cycles, capped at one past safe) by
  // which the receiver reaches the ball before every opponent, the cycles
  // from now until he has it, and whether the kick reached its speed.
  struct Race {
    int margin = 0;
    int received = 0;
    // The kicks give the ball the asked-for speed.
    bool full_speed = false;
  };
  // The race of `mate` for the ball kicked from `from` towards `velocity`;
  // nothing when he does not reach it, cannot control it, or it rolls into
  // our goal area.
  [[nodiscard]] std::optional<Race> race(const State& state, const KickPlanner& planner,
                                        const world::PlayerEstimate& mate,
                                        const rcss::params::PlayerType& mate_type,
                                        const Eigen::Vector2d& from,
                                        const Eigen::Vector2d& velocity) const;

  double base_utility_;
  double end_speed_;
  int preferred_ = 0;
};

}  // namespace hamr::agent::controller::behaviors
