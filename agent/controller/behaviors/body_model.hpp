#pragma once

#include "agent/controller/action.hpp"
#include "agent/controller/state.hpp"
#include "rcss/params/player_type.hpp"
#include "rcss/params/server_params.hpp"

#include <Eigen/Core>

#include <optional>

namespace hamr::agent::controller::behaviors {

// A kick the model planned: the command and the ball velocity it gives.
struct KickPlan {
  rcss::commands::Kick kick;
  Eigen::Vector2d ball_velocity{0.0, 0.0};
  // True when the planned velocity is the one asked for (within 1e-6); false
  // when maxpower, ball_accel_max or ball_speed_max cut it short.
  bool reaches = false;
};

// Where and when the robot can first get the ball under control, and the
// body command that starts the chase this cycle.
struct InterceptPlan {
  int cycles = 0;
  Eigen::Vector2d point{0.0, 0.0};
  // Turns the chase makes before its dashes (0: it dashes at once, or the
  // ball comes to it).
  int turns = 0;
  // The dashes' direction off the body after the turns, degrees: 0 forward,
  // otherwise a v13+ omni-dash (side or back, at side_dash_rate to
  // back_dash_rate of the power) that needs no turn.
  double dash_direction = 0.0;
  // This cycle's command: the first turn, the first dash (full power, less
  // when a full one would carry the robot past the meeting point by
  // `cycles`), or, when the ball comes within reach with no dash at all, a
  // turn to face where it will be.
  BodyCommand command = rcss::commands::Turn{0.0};
};

// The RCSS physics of one robot and the ball, from the parameters the agent
// received (server_param and its own player_type): kick, dash, turn and ball
// motion as rcssserver computes them, so behaviors never hard-code physics
// constants. Positions, velocities and angles are in the robot's team frame
// (State's frame; angles in degrees, 0 = +x). A plain value; the behaviors
// of one agent share one instance by const reference. Thread-compatible.
class BodyModel {
 public:
  BodyModel(rcss::params::ServerParams server, rcss::params::PlayerType type);

  [[nodiscard]] const rcss::params::ServerParams& server() const { return server_; }
  [[nodiscard]] const rcss::params::PlayerType& type() const { return type_; }

  // player_size + ball_size + kickable_margin of our type.
  [[nodiscard]] double kickable_area() const;
  // True when the ball is known and within the kickable area.
  [[nodiscard]] bool kickable(const State& state) const;
  // True when we are the goalie and the ball is within the catchable length
  // (catchable_area_l × the type's stretch): a catch towards it succeeds.
  [[nodiscard]] bool catchable(const State& state) const;

  // Direction of `point` relative to our body, degrees in [-180, 180].
  [[nodiscard]] double relative_angle(const State& state, const Eigen::Vector2d& point) const;

  // The share of a kick's power that becomes ball acceleration for the
  // ball where it is now: kick_power_rate × (1 − 0.25·dir_diff/180° −
  // 0.25·(distance − player_size − ball_size)/kickable_margin), as
  // rcssserver's Player::kick. 0 when the ball is not kickable.
  [[nodiscard]] double kick_rate(const State& state) const;
  // The kick that turns the ball's velocity into `velocity` (or as near as
  // one kick gets: the direction is kept, the size cut by maxpower,
  // ball_accel_max and ball_speed_max). Nothing when the ball is not
  // kickable.
  [[nodiscard]] std::optional<KickPlan> kick_for_velocity(const State& state,
                                                          const Eigen::Vector2d& velocity) const;
  // The speed a ball needs now to travel `distance` and still move at
  // `end_speed` there: distance·(1 − ball_decay) + end_speed, capped at
  // ball_speed_max.
  [[nodiscard]] double first_speed(double distance, double end_speed) const;
  // How far a ball kicked at `speed` rolls in `cycles`:
  // speed·(1 − ball_decay^cycles)/(1 − ball_decay).
  [[nodiscard]] double ball_travel(double speed, int cycles) const;
  // Where the ball will be after `cycles` with no one touching it.
  [[nodiscard]] Eigen::Vector2d ball_after(const State& state, int cycles) const;

  // The turn moment that rotates the body by `degrees` at our speed:
  // degrees·(1 + inertia_moment·speed), clamped to [minmoment, maxmoment].
  [[nodiscard]] double turn_moment(const State& state, double degrees) const;
  // The degrees a turn of `moment` turns the body, at our speed (rcssserver:
  // moment / (1 + inertia_moment·|v|)); the inverse of turn_moment within
  // the moment limits.
  [[nodiscard]] double turn_angle(const State& state, double moment) const;
  // The forward dash power that makes our speed along the body `speed` next
  // cycle (accel = power·dash_power_rate·effort, our effort from
  // sense_body), clamped to [min_dash_power, max_dash_power].
  [[nodiscard]] double dash_power_for_speed(const State& state, double speed) const;
  // The highest dash power worth spending on a move that is not urgent:
  // max_dash_power while our stamina is above the recovery/effort decrease
  // threshold (recover_dec_thr·stamina_max) plus a reserve of 10% of
  // stamina_max, else stamina_inc_max (what one cycle recovers), so running
  // back to position never wears the robot down.
  [[nodiscard]] double sustainable_power(const State& state) const;
  // Cycles to get within `radius` of `target` from where we are: the turns
  // the inertia model needs, then full-power dashes (speed capped at
  // player_speed_max, decaying by player_decay). 0 when already there.
  [[nodiscard]] int cycles_to_reach(const State& state, const Eigen::Vector2d& target,
                                    double radius) const;
  // Our own chase of the ball, simulated cycle by cycle with the server's
  // model (rcssserver's dash, turn, speed cap and decay, our effort): the
  // first cycle k (up to `horizon`) at which the ball, rolling untouched,
  // can be within `control_radius()` of us, trying for each k, in this
  // order, dashes along the body as it is (the ball within the control
  // radius of the body line), an omni-dash straight at the ball's point
  // without turning, and one to three turns to face the point, then
  // forward dashes. The point is aimed at from our
  // inertia point (where we drift to by k): every dash adds to that drift.
  // Nothing if the ball is unknown or out of reach within the horizon.
  [[nodiscard]] std::optional<InterceptPlan> intercept(const State& state, int horizon) const;
  // The distance from the ball our chase aims for: the kickable area less
  // a 0.1 m buffer (at least 70% of it), so the ball's and our own noise do
  // not leave it just out of reach.
  [[nodiscard]] double control_radius() const;
  // The same for an opponent (by estimate, default-type physics).
  [[nodiscard]] int opponent_cycles_to_ball(const State& state, const Eigen::Vector2d& from,
                                            int horizon) const;

  // One body command towards `target`: a turn when the target is off the
  // body direction by more than the angle `tolerance` subtends (at least
  // 5°), otherwise a dash with at most `max_power` that does not
  // overshoot. Nothing when within `tolerance` already.
  [[nodiscard]] std::optional<BodyCommand> go_to(const State& state, const Eigen::Vector2d& target,
                                                 double tolerance, double max_power) const;

 private:
  rcss::params::ServerParams server_;
  rcss::params::PlayerType type_;
};

}  // namespace hamr::agent::controller::behaviors
