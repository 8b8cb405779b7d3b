#pragma once

#include <set>
#include <string>
#include <string_view>
#include <variant>

#include <tl/expected.hpp>

#include "agent/coordinator/task.hpp"

namespace hamr::agent::telemetry {

// Control messages the manager writes to a robot's stdin, one JSON object a
// line, told apart by "type" (docs/telemetry.md has an example of each).

// {"type":"inject_task","id":3,"kind":"mark","params":{"unum":9},
//  "priority":2,"deadline_cycles":300,"robots_needed":1}
struct InjectTask {
  coordinator::Task task;
  friend bool operator==(const InjectTask& a, const InjectTask& b) {
    return a.task.id == b.task.id && a.task.kind == b.task.kind &&
           a.task.params.unum == b.task.params.unum && a.task.params.point == b.task.params.point &&
           a.task.params.radius == b.task.params.radius && a.task.params.name == b.task.params.name &&
           a.task.priority == b.task.priority && a.task.deadline_cycles == b.task.deadline_cycles &&
           a.task.robots_needed == b.task.robots_needed;
  }
};

// {"type":"cancel_task","id":3}
struct CancelTask {
  int id = 0;
  friend bool operator==(const CancelTask&, const CancelTask&) = default;
};

// {"type":"set_goal","kind":"formation","name":"4-3-3"} or kind "play".
struct SetGoal {
  enum class Kind { Formation, Play };
  Kind kind = Kind::Formation;
  std::string name;
  friend bool operator==(const SetGoal&, const SetGoal&) = default;
};

// {"type":"set_comm","layers":["coordinator","deliberator"]}: the layers
// allowed to talk (the LMA baseline); HAMR lets only the Coordinator talk.
struct SetComm {
  std::set<std::string> layers;
  friend bool operator==(const SetComm&, const SetComm&) = default;
};

// {"type":"shutdown"}: say bye and exit.
struct Shutdown {
  friend bool operator==(const Shutdown&, const Shutdown&) = default;
};

using ControlMessage = std::variant<InjectTask, CancelTask, SetGoal, SetComm, Shutdown>;

// Why a control line was refused: a stable code (for the manager) and a
// human-readable message.
struct ControlError {
  // "control.bad_json", "control.not_an_object", "control.unknown_type",
  // "control.missing_field", "control.bad_field".
  std::string code;
  std::string message;
  friend bool operator==(const ControlError&, const ControlError&) = default;
};

// The layer names set_comm accepts.
inline constexpr std::string_view kLayers[] = {"controller", "sequencer", "deliberator",
                                               "coordinator"};

// Parses and validates one control line: task id 0..99, a known kind with
// the parameters it needs (mark/pass_to: params.unum 1..11; goto: params.x,
// params.y; guard: also params.radius > 0; formation/play: params.name),
// priority an integer (default 0), deadline_cycles >= 0 (default 0: none),
// robots_needed 1..11 (default 1); layer names from kLayers. Never throws.
[[nodiscard]] tl::expected<ControlMessage, ControlError> parse_control(std::string_view line);

}  // namespace hamr::agent::telemetry
