#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "agent/controller/action.hpp"
#include "agent/coordinator/coordinator.hpp"
#include "agent/telemetry/control_message.hpp"
#include "agent/world/world_state.hpp"
#include "rcss/params/player_type.hpp"
#include "rcss/params/server_params.hpp"

namespace hamr::agent::robot {

// A telemetry event a layer wants sent (`play`, `replan`…), with its fields.
struct LayerEvent {
  std::string name;
  nlohmann::json fields = nlohmann::json::object();
};

// The deciding layers below the Coordinator — Deliberator, Sequencer and
// Controller — as the Robot drives them once a cycle. The HAMR stack and
// the baselines (reactive, LMA) are implementations chosen by --arch; the
// Robot owns the one it was given. Not thread-safe.
class DecisionLayers {
 public:
  virtual ~DecisionLayers() = default;

  // One cycle: the Deliberator when the Sequencer asks (or an alert came),
  // the Sequencer's run_play, the Controller's arbitration. Returns the
  // action to send (its say channel is ignored: only the outbound queue
  // talks) and appends telemetry events to `events`. The Coordinator tells
  // which task this robot holds and whom it marks; layers that talk (LMA)
  // push onto coordinator.outbound().
  virtual controller::Action decide(const world::WorldState& world,
                                    coordinator::Coordinator& coordinator,
                                    std::vector<LayerEvent>& events) = 0;

  // A team goal from the manager (formation or play type).
  virtual void set_goal(const telemetry::SetGoal& goal) = 0;

  // An appreciable change the Coordinator noticed (assignee silent, task
  // cancelled…): the Deliberator replans at the next decide().
  virtual void alert(const coordinator::CoordinatorReport::Alert& alert) = 0;

  // The robot's heterogeneous player type became known or changed (the
  // automatic assignment at the first kick-off, a substitution). Layers that
  // model the robot's body rebuild that model; the default ignores it.
  virtual void set_player_type(const rcss::params::ServerParams& /*server*/,
                               const rcss::params::PlayerType& /*type*/) {}
};

}  // namespace hamr::agent::robot
