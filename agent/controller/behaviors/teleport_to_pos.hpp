#pragma once

#include "agent/controller/behaviors/soccer_behavior.hpp"

namespace hamr::agent::controller::behaviors {

// TeleportToPos: `(move X Y)` to the formation position the Sequencer sets,
// only where the server allows it (before kick-off and after a goal). Utility
// 1.0 while more than 0.5 m from the position, so it wins over everything
// else then; declines during play.
class TeleportToPos : public SoccerBehavior {
 public:
  using SoccerBehavior::SoccerBehavior;

  void set_position(const Eigen::Vector2d& position) { position_ = position; }

  // True in the modes in which the server executes a player's move.
  [[nodiscard]] static bool move_allowed(rcss::PlayMode mode);

 protected:
  Vote do_gen_action(const State& state) override;

 private:
  std::optional<Eigen::Vector2d> position_;
};

}  // namespace hamr::agent::controller::behaviors
