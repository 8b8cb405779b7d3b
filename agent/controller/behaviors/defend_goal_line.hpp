#pragma once

#include "agent/controller/behaviors/soccer_behavior.hpp"

#include <array>

namespace hamr::agent::controller::behaviors {

// DefendGoalLine (goalie): stands where it best covers the shots from the
// ball (where it will be when an opponent can first play it, at most 5
// cycles ahead), searching the bisector of the shot angle (the angle the
// ball sees between two targets 0.6 m inside the posts) first.
//
// A shot — from the ball to a target on our goal line at a speed — is
// covered when the ball comes within the catch reach (GoalieReach, less
// 0.1 m) of the goalie before it crosses the line, the goalie dashing
// square to its path one cycle after the kick (it sees the kick a cycle
// late) on the back side of its side-on stance (the worse side);
// `shot_gap` is the shortfall (≤ 0: covered). A point is rated against
// nine targets evenly across the mouth between the two above, each at
// ball_speed_max, 0.5 and 1.0 slower (`coverage`): nearer the ball the
// goalie has less to cover but less time, and off the centre the near
// post's shots arrive sooner. A shooter picks the open shot, so the rating
// is the worst gap first (then the shots covered, then the total
// shortfall). The points tried lie on the bisector and on seven lines from the
// ball aimed across ±4.5 m of the mouth (the goal centre's among them), at
// 0.5 m steps of distance from the goal centre from the old rule's depth —
// 25% of the ball's distance, between 1 m and 6 m — out to 7 m, half the
// ball's distance, or 3 m short of the ball; the best rated wins, ties to
// the first tried (the bisector's deepest point). Beyond 35 m from our goal (no one shoots from
// there) it keeps the bisector's deepest point. Always at least 1 m in front
// of the goal line and within the goal mouth (|y| ≤ goal_width/2 − 0.5).
//
// More than 2 m from its spot it runs there (turn, then dash); nearer it
// steps there in any direction without turning; at the spot it turns
// side-on to the ball (within 20°, the square direction nearer its body),
// so a shot to either side needs no turn. Utility 0.45; declines for field
// players, without the ball, or at the spot in its stance.
class DefendGoalLine : public SoccerBehavior {
 public:
  using SoccerBehavior::SoccerBehavior;

  [[nodiscard]] Eigen::Vector2d spot(const State& state) const;
  // The side-on body direction (degrees, team frame) for the ball now.
  [[nodiscard]] double stance_deg(const State& state) const;
  // The ball the goalie guards: the ball after min(opponent_cycles, 5)
  // cycles.
  [[nodiscard]] Eigen::Vector2d guarded_ball(const State& state) const;
  // The goalie at `goalie` against a shot from `ball` to `target` at
  // `speed` (above): metres it falls short, ≤ 0 when covered.
  [[nodiscard]] double shot_gap(const Eigen::Vector2d& ball, const Eigen::Vector2d& goalie,
                                const Eigen::Vector2d& target, double speed) const;
  // The shots of the rating grid a goalie at `goalie` covers, and the sum
  // of its shortfalls on the others.
  struct Coverage {
    int covered = 0;
    double shortfall = 0.0;
    // The largest gap of the grid (≤ 0: every shot covered).
    double worst = -1e9;
    // Ranks a point: the smaller worst gap (above 0), then more covered,
    // then the smaller shortfall.
    [[nodiscard]] bool better_than(const Coverage& other) const;
  };
  [[nodiscard]] Coverage coverage(const Eigen::Vector2d& ball, const Eigen::Vector2d& goalie) const;
  // ball_speed_max, 0.5 and 1.0 slower.
  [[nodiscard]] std::array<double, 3> shot_speeds() const;

 protected:
  Vote do_gen_action(const State& state) override;
};

}  // namespace hamr::agent::controller::behaviors
