#pragma once

#include "agent/controller/state.hpp"
#include "rcss/geometry/field.hpp"

#include <Eigen/Core>

#include <array>

namespace hamr::agent::sequencer {

// What one of our robots does while the opponents take a set play (free
// kick, kick-in, corner) with the ball in our half.
struct SetPlayDuty {
  enum class Kind {
    // Keep the formation home (kept clear of the ball).
    Home,
    // Stand in the ball's way to our goal: kSetPlayClearance from the ball
    // on its line to our goal centre.
    Wall,
    // Mark `opponent`, a likely receiver, at `spot`.
    Mark,
  };
  Kind kind = Kind::Home;
  int opponent = 0;
  Eigen::Vector2d spot{0.0, 0.0};
};

// The Sequencer's defence of the opponents' set plays in our half (issue 15:
// HELIOS base scored 4–7 goals a game within 40 cycles of its free kicks,
// kick-ins and corners, the receiver free beside the taker). Every robot
// computes the same assignment from its own world model, as it does the
// taker of our set plays, so no message is needed:
//
// 1. The wall: with the ball within kWallRange of our goal, the field
//    player whose home is nearest the wall spot (the clearance distance from
//    the ball towards our goal centre) stands there.
// 2. The likely receivers: every known opponent but the taker (the one
//    nearest the ball), seen within kMaxAge cycles, within kThreatRange of
//    our goal or of the ball, nearest our goal first. Each gets the free
//    field player whose home is nearest his marking spot: kMarkDistance
//    from him towards the mean of the directions to our goal and to the
//    ball (goal-side and in the passing lane), kept out of the clearance
//    circle round the ball.
// 3. Everyone else keeps his home.
//
// `homes` are the robots' formation homes (index unum − 1; the goalie's is
// ignored: it keeps goal). Pure function; thread-safe.
class SetPlayDefence {
 public:
  // The Sequencer's distance from the ball in their set plays: a metre
  // beyond the clear distance the referee enforces.
  static constexpr double kClearance = rcss::geometry::kKickOffClearDistance + 1.0;
  static constexpr double kWallRange = 40.0;
  static constexpr double kThreatRange = 25.0;
  static constexpr double kMarkDistance = 1.5;
  static constexpr int kMaxAge = 20;

  // The duty of every robot (index unum − 1; the goalie's is Home).
  [[nodiscard]] static std::array<SetPlayDuty, 11> assign(
      const controller::State& state, const std::array<Eigen::Vector2d, 11>& homes);
  // The marking spot for a receiver at `opponent` with the ball at `ball`.
  [[nodiscard]] static Eigen::Vector2d mark_spot(const Eigen::Vector2d& opponent,
                                                 const Eigen::Vector2d& ball);
  // `at` pushed out of the clearance circle round `ball`, away from it.
  [[nodiscard]] static Eigen::Vector2d clear_of(const Eigen::Vector2d& ball, const Eigen::Vector2d& at);
};

}  // namespace hamr::agent::sequencer
