#pragma once

#include <optional>
#include <vector>

#include "agent/deliberator/deliberator.hpp"
#include "agent/robot/decision_layers.hpp"
#include "rcss/params/player_type.hpp"
#include "rcss/params/server_params.hpp"

namespace hamr::agent::robot {

// The HAMR stack below the Coordinator: the Deliberator (which owns the
// Sequencer and, through it, the Controller's behaviors). Each cycle it
// hands the Deliberator the task the Coordinator awarded us and the
// Sequencer our marking choice, runs Deliberator::step, reports replans and
// new plays, and passes the Deliberator's help requests to the
// Coordinator's auction. Owns the Deliberator; not thread-safe.
class HamrLayers : public DecisionLayers {
 public:
  HamrLayers(rcss::params::ServerParams server, rcss::params::PlayerType type);

  controller::Action decide(const world::WorldState& world, coordinator::Coordinator& coordinator,
                            std::vector<LayerEvent>& events) override;
  // Applied at the next decide(), when there is a state to decompose with.
  void set_goal(const telemetry::SetGoal& goal) override;
  void alert(const coordinator::CoordinatorReport::Alert& alert) override;
  void set_player_type(const rcss::params::ServerParams& server,
                       const rcss::params::PlayerType& type) override;

 private:
  deliberator::Deliberator deliberator_;
  std::vector<telemetry::SetGoal> pending_goals_;
  int goal_ids_ = 0;
};

}  // namespace hamr::agent::robot
