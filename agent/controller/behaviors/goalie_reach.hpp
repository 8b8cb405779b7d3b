#pragma once

#include "agent/controller/action.hpp"
#include "agent/controller/behaviors/body_model.hpp"
#include "agent/controller/state.hpp"

#include <Eigen/Core>

namespace hamr::agent::controller::behaviors {

// What a goalie can reach in the few cycles a shot leaves it, by the
// server's model (rcssserver player.cpp, the same equations hamr-sim
// implements), so the goalie's behaviors and their tests agree on it:
//
// - the catch: a (catch DIR) succeeds when the ball, now, lies in the
//   rectangle of length catchable_area_l × the type's stretch and width
//   catchable_area_w turned DIR off the body; turned the best way that is
//   every ball within √(l² + (w/2)²) of the goalie;
// - the v13+ dash in any direction: a full dash at `dir` off the body
//   accelerates by max_dash_power·dash_power_rate·effort·rate(dir), rate 1
//   ahead, side_dash_rate square to the body, back_dash_rate behind, linear
//   in between; the speed is capped at player_speed_max and decays by
//   player_decay each cycle. Dashing straight at a point needs no turn, the
//   cycle a shot never leaves.
//
// A plain view of a BodyModel (not owned; it must outlive this).
class GoalieReach {
 public:
  explicit GoalieReach(const BodyModel& model) : model_(&model) {}

  // √(l² + (w/2)²) for l = catchable_area_l × stretch, w = catchable_area_w.
  [[nodiscard]] double catch_reach() const;
  // The catch direction (degrees off the body, within [min_catch_angle,
  // max_catch_angle]) that puts a ball at `relative` (body frame) inside the
  // catchable rectangle: straight at it when it is within the length,
  // otherwise turned just enough that it lies at the rectangle's far end.
  [[nodiscard]] double catch_direction(const Eigen::Vector2d& relative) const;

  // True when a catch can take a ball at `relative` (body frame): with the
  // direction catch_direction gives, clamped to [min_catch_angle,
  // max_catch_angle] (±90° in v19: a ball behind the goalie cannot be
  // caught), the ball lies inside the rectangle shrunk by `margin`.
  [[nodiscard]] bool can_catch(const Eigen::Vector2d& relative, double margin) const;

  // The share of a dash's power a dash `direction_deg` off the body keeps
  // (1 ahead, side_dash_rate square, back_dash_rate behind, linear between).
  [[nodiscard]] double dash_rate(double direction_deg) const;
  // `direction_deg` rounded to dash_angle_step and kept within
  // [min_dash_angle, max_dash_angle], as the server executes it.
  [[nodiscard]] double dash_direction(double direction_deg) const;
  // How far `dashes` full dashes from rest in a direction of `rate` carry
  // the goalie (effort_max of our type).
  [[nodiscard]] double dash_distance(double rate, int dashes) const;

  // Where the goalie is after `cycles` cycles of full dashes straight at
  // `target` (the direction fixed now), drifting with its velocity.
  [[nodiscard]] Eigen::Vector2d after_dashes(const State& state, const Eigen::Vector2d& target,
                                             int cycles) const;
  // True when after `cycles` such cycles `target` is within `reach` of it
  // and on the side of its body a catch can take it (can_catch, margin
  // catch_reach − reach).
  [[nodiscard]] bool reaches(const State& state, const Eigen::Vector2d& target, int cycles,
                             double reach) const;
  // The dash straight at `target` without turning: full power, or less
  // when the goalie would otherwise overshoot a target nearer than a
  // cycle's run.
  [[nodiscard]] rcss::commands::Dash dash_at(const State& state, const Eigen::Vector2d& target) const;

 private:
  [[nodiscard]] double effort(const State& state) const;

  const BodyModel* model_;
};

}  // namespace hamr::agent::controller::behaviors
