#pragma once

#include <chrono>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>

#include <array>
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "agent/coordinator/coordinator.hpp"
#include "agent/coordinator/outbound_queue.hpp"
#include "agent/coordinator/say_arbiter.hpp"
#include "agent/coordinator/solo_tasks.hpp"
#include "agent/robot/decision_layers.hpp"
#include "agent/telemetry/telemetry.hpp"
#include "agent/world/world_model.hpp"
#include "rcss/sensors/server_message.hpp"

namespace hamr::agent::robot {

// How a robot is set up.
struct RobotConfig {
  std::string team = "HAMR";
  bool goalie = false;
  // The uniform number this robot rejoins as (`--reconnect`), 0 for a fresh
  // join: the server's `(reconnect SIDE MODE)` reply does not repeat it.
  int reconnect_unum = 0;
  coordinator::CoordinatorParams coordinator{};
  // Whether the robot has a Coordinator (HAMR): the auction, the marking
  // assignment and the team-mate model. Without one (the baselines) heard
  // messages go straight to the world model and the layers, and injected
  // tasks are decided alone (SoloTasks).
  bool coordinated = true;
  // Which layers may talk at start (HAMR: the Coordinator only; LMA: its
  // --comm-layers; the reactive baseline: none).
  std::set<coordinator::Layer> talking{coordinator::Layer::Coordinator};
};

// What one decision cycle produced.
struct CycleOutput {
  // The datagram to send: the action's commands (at most one body command)
  // and the say arbiter's say, in canonical text; "" when there is nothing.
  std::string commands;
  // Wall time of the decision (world model export to commands).
  std::chrono::nanoseconds decision_time{0};
};

// One robot without its network: server messages go in (absorb), a
// cycle's commands come out (decide). Inside: the world model (State), the
// Coordinator (gen_utility, auction, marking; HAMR only — the baselines
// keep injected tasks alone), the deciding layers (Deliberator, Sequencer,
// Controller, or a baseline's) and the say arbiter of the architecture,
// which picks the cycle's one say from the robot's outbound queue. Every decision and message
// goes to telemetry. Control lines from the manager are applied between
// cycles (control). The Coordinator is created when the init reply tells
// our uniform number; tasks that arrive before are refused.
// Owns the world model, Coordinator and layers; writes to a Telemetry it
// does not own. Not thread-safe: one robot thread.
class Robot {
 public:
  // With HAMR's say arbiter.
  Robot(RobotConfig config, std::unique_ptr<DecisionLayers> layers,
        telemetry::Telemetry& telemetry);
  Robot(RobotConfig config, std::unique_ptr<DecisionLayers> layers,
        std::unique_ptr<coordinator::SayArbiter> arbiter, telemetry::Telemetry& telemetry);

  // Feeds one server message (init reply, parameters, sensors, hear…).
  void absorb(const rcss::sensors::ServerMessage& message);

  // Applies one control line (JSON); invalid lines are reported as a
  // `control_error` event, never thrown.
  void control(std::string_view line);

  // One decision cycle at the world model's current time.
  [[nodiscard]] CycleOutput decide();
  // Hands the telemetry emitted so far to the stream's writer (the robot
  // loop calls it once a cycle, after the commands went out).
  void flush_telemetry() { telemetry_.flush(); }

  [[nodiscard]] bool shutdown_requested() const { return shutdown_; }
  // True once the referee announced time_over.
  [[nodiscard]] bool time_over() const;
  [[nodiscard]] const world::WorldModel& world_model() const { return world_; }
  // Nullptr before the init reply, and always without a Coordinator.
  [[nodiscard]] const coordinator::Coordinator* coordinator() const {
    return coordinator_ ? &*coordinator_ : nullptr;
  }
  [[nodiscard]] int cycles_decided() const { return cycles_; }
  // Messages the say arbiter blocked so far, per layer (indexed as
  // coordinator::kAllLayers).
  [[nodiscard]] const std::array<std::uint64_t, coordinator::kAllLayers.size()>& blocked_totals()
      const {
    return blocked_totals_;
  }
  // {"controller": n, "sequencer": n, "deliberator": n, "coordinator": n,
  // "total": n} of blocked_totals(), for telemetry_end.
  [[nodiscard]] nlohmann::json blocked_json() const;

 private:
  void ensure_coordinator();
  void apply_talking();
  // A team-mate's say in an architecture without a Coordinator: world
  // updates fused into the world model, layer messages kept for the layers.
  void hear_alone(const rcss::sensors::Hear& hear);
  void report(const coordinator::CoordinatorReport& report, int cycle);
  void report_task_events(const std::vector<coordinator::TaskEvent>& events, int cycle);
  void control_error(std::string code, std::string message, int cycle);

  RobotConfig config_;
  std::unique_ptr<DecisionLayers> layers_;
  telemetry::Telemetry& telemetry_;
  world::WorldModel world_;
  std::unique_ptr<coordinator::SayArbiter> arbiter_;
  std::optional<coordinator::Coordinator> coordinator_;
  std::optional<coordinator::SoloTasks> solo_;
  // The robot's one outbound queue: every layer that talks pushes here.
  coordinator::OutboundQueue outbound_;
  std::vector<coordinator::Message> heard_for_layers_;
  std::array<std::uint64_t, coordinator::kAllLayers.size()> blocked_totals_{};
  bool initialised_ = false;
  bool shutdown_ = false;
  int cycles_ = 0;
  // The player type id the layers were last told about (-1: none yet).
  int layers_type_id_ = -1;
};

}  // namespace hamr::agent::robot
