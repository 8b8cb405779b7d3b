#pragma once

#include "agent/controller/behaviors/kick_planner.hpp"
#include "agent/controller/behaviors/soccer_behavior.hpp"

#include <Eigen/Core>

#include <optional>

namespace hamr::agent::controller::behaviors {

// ClearBall: kicks the ball as hard as the kick model allows away from our
// goal. Its aim is 30 m upfield towards the touch line on the ball's side
// (`target`), turned by up to ±60° in 10° steps when that gives the ball
// to a team-mate or keeps it longer from every opponent: each direction is
// kicked by the planner (one or two kicks) and raced on the ball's path
// (first_opponent_cycle, the positioning kick's delay as their head start,
// against our team-mates seen within 20 cycles, reach 0.2 m short): a
// direction a team-mate reaches 2 cycles or more before every opponent is
// ours, and of those the widest margin (6 cycles or more equal) wins; with
// none ours, the direction whose first opponent gets there latest wins, a
// clearance out of every opponent's reach for `kSafeCycles` counting as
// safe; among equals the one nearest the aim. Never towards our own goal (within 85° of straight
// upfield) nor on a path through our goal area. Utility 0.8 in our third
// (x < −17.5) under pressure (an opponent within 4 m), 0.6 in our third
// otherwise, elsewhere 0.15 + 0.4·ramp(4 m − nearest opponent, 0, 3 m) in
// our half and 0.1 beyond. Declines without the ball.
class ClearBall : public SoccerBehavior {
 public:
  using SoccerBehavior::SoccerBehavior;

  // Where a clearance from `from` aims before the race turns it.
  [[nodiscard]] static Eigen::Vector2d target(const Eigen::Vector2d& from);

  // The clearance the race chooses: its kick sequence (the first kick to
  // send now, the ball's velocity after the last), the first cycle an
  // opponent can reach it (nothing: none within the horizon) and, when it
  // is ours, the first cycle a team-mate can. Nothing when the ball is not
  // kickable or no direction can be kicked.
  struct Choice {
    KickSequence sequence;
    std::optional<int> opponent_cycle;
    std::optional<int> teammate_cycle;
  };
  [[nodiscard]] std::optional<Choice> choose(const State& state) const;

 protected:
  Vote do_gen_action(const State& state) override;
};

}  // namespace hamr::agent::controller::behaviors
