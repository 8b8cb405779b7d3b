#pragma once

#include <array>
#include <optional>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "agent/world/high_level_state.hpp"
#include "agent/world/world_state.hpp"
#include "rcss/params/player_type.hpp"
#include "rcss/params/server_params.hpp"
#include "rcss/play_mode.hpp"
#include "rcss/side.hpp"

namespace hamr::agent::world {

// The high-level world model (thesis' HLWM): facts derived from a
// WorldState — possession, the offside lines, the deepest attacker, who is
// fastest to the ball (cycles to intercept with the dash model), the play
// situation and whether we can kick. Holds references to the parameters and
// player types it is built with (they must outlive it); analyse() is a pure
// function of its argument, so one instance may be shared by threads.
class HighLevelWorldModel {
 public:
  // Estimates with less confidence than this are ignored.
  static constexpr double kMinConfidence = 0.1;

  // How a player would meet the ball.
  struct Interception {
    int cycles = HighLevelState::kUnreachable;
    Eigen::Vector2d point{0.0, 0.0};
  };

  // `types[id]` is player type `id`; unknown ids use types[0] (or the
  // defaults of `server` when `types` is empty). The model keeps a view of
  // `types`: the caller keeps them alive as long as the model.
  HighLevelWorldModel(const rcss::params::ServerParams& server,
                      std::span<const rcss::params::PlayerType> types);

  // Every fact of HighLevelState for `state` (its high_level member is not
  // read).
  [[nodiscard]] HighLevelState analyse(const WorldState& state) const;

  // The first cycle k (0 when the ball is kickable now) at which a player at
  // `position` moving with `velocity`, facing `body` (radians, nullopt when
  // unknown: no turn is charged), can have the ball of `ball` (predicted
  // with ball_decay) within its kickable area: one turn cycle if the ball is
  // off its body line, then full-power dashes (max_dash_power ·
  // dash_power_rate · effort_max, capped by player_accel_max and
  // player_speed_max, decaying by player_decay). kUnreachable if not within
  // kUnreachable − 1 cycles.
  [[nodiscard]] Interception intercept(const Eigen::Vector2d& position,
                                       const Eigen::Vector2d& velocity,
                                       std::optional<double> body,
                                       const rcss::params::PlayerType& type,
                                       const BallEstimate& ball) const;

  // The part of intercept() that depends only on the player type: the
  // kickable area, the full-power dash acceleration and dash_reach[n], the
  // distance covered by n full-power dashes from rest. analyse() works it out
  // once per type and shares it between the players of that type; the
  // arithmetic is the same as intercept()'s, so the answers are bit-identical.
  struct DashModel {
    double kickable = 0.0;
    std::array<double, HighLevelState::kUnreachable> dash_reach{};
    // Whether more dashes never reach less (true unless the parameters make
    // the speed negative): then a cycle the ball is out of reach without a
    // turn is out of reach with one too, and the turn need not be worked out.
    bool reach_grows = true;
  };
  // path[k]: the ball's predicted position after k cycles (path[0] is where
  // it is now), decaying by ball_decay. The same for every player, so
  // analyse() predicts it once.
  using BallPath = std::array<Eigen::Vector2d, HighLevelState::kUnreachable>;

  [[nodiscard]] DashModel dash_model(const rcss::params::PlayerType& type) const;
  // dash_model() of each of `types`, in order, for the constructor's table.
  [[nodiscard]] static std::vector<DashModel> dash_models(
      const rcss::params::ServerParams& server, std::span<const rcss::params::PlayerType> types);
  // As the first constructor, with `dash_models[i]` = dash_model(types[i])
  // worked out by the caller (dash_models()), who keeps them as long as the
  // types: a robot's types change only with the parameter messages, so
  // analyse() need not redo them every cycle. A table of another size than
  // `types` is ignored.
  HighLevelWorldModel(const rcss::params::ServerParams& server,
                      std::span<const rcss::params::PlayerType> types,
                      std::span<const DashModel> dash_models);
  [[nodiscard]] BallPath ball_path(const BallEstimate& ball) const;
  // intercept() with the type's dash model and the ball's path already
  // worked out (by dash_model() and ball_path()), looking only at the
  // cycles before `give_up`: a player who needs `give_up` or more is
  // kUnreachable (analyse() asks each player only to beat the team's best
  // so far).
  [[nodiscard]] Interception intercept(const Eigen::Vector2d& position,
                                       const Eigen::Vector2d& velocity,
                                       std::optional<double> body,
                                       const rcss::params::PlayerType& type,
                                       const DashModel& dash, const BallPath& path,
                                       int give_up = HighLevelState::kUnreachable) const;

  // The play mode as seen by the team playing on `side`.
  [[nodiscard]] static PlaySituation situation(rcss::PlayMode mode, rcss::Side side);

  // max(second-last opponent x, ball x, 0) over the opponents (numbered and
  // unnumbered) and ball known with at least kMinConfidence.
  [[nodiscard]] static double offside_line(const WorldState& state);
  // min(our second-last player x, ball x, 0), ourselves included.
  [[nodiscard]] static double defense_line(const WorldState& state);
  // The known opponent with the smallest x, not a goalie; 0 if none.
  [[nodiscard]] static int deepest_attacker(const WorldState& state);

 private:
  const rcss::params::PlayerType& type(int id) const;

  const rcss::params::ServerParams& server_;
  std::span<const rcss::params::PlayerType> types_;
  // Empty, or one per entry of types_.
  std::span<const DashModel> dash_models_;
  rcss::params::PlayerType default_type_;
};

}  // namespace hamr::agent::world
