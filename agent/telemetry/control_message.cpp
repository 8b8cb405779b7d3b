#include "agent/telemetry/control_message.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace hamr::agent::telemetry {
namespace {

using nlohmann::json;
using Result = tl::expected<ControlMessage, ControlError>;

tl::unexpected<ControlError> missing(std::string_view field) {
  return tl::make_unexpected(
      ControlError{"control.missing_field", fmt::format("missing field \"{}\"", field)});
}

tl::unexpected<ControlError> bad(std::string_view field, std::string_view why) {
  return tl::make_unexpected(
      ControlError{"control.bad_field", fmt::format("field \"{}\": {}", field, why)});
}

// An integer field within [low, high]; `fallback` when absent (nullopt:
// required).
tl::expected<int, ControlError> int_field(const json& object, std::string_view name, int low,
                                          int high, std::optional<int> fallback) {
  const auto found = object.find(name);
  if (found == object.end()) {
    if (fallback) {
      return *fallback;
    }
    return missing(name);
  }
  if (!found->is_number_integer()) {
    return bad(name, "must be an integer");
  }
  const auto value = found->get<long long>();
  if (value < low || value > high) {
    return bad(name, fmt::format("must be in {}..{}", low, high));
  }
  return static_cast<int>(value);
}

tl::expected<double, ControlError> number_field(const json& object, std::string_view name) {
  const auto found = object.find(name);
  if (found == object.end()) {
    return missing(fmt::format("params.{}", name));
  }
  if (!found->is_number()) {
    return bad(fmt::format("params.{}", name), "must be a number");
  }
  const double value = found->get<double>();
  if (!std::isfinite(value)) {
    return bad(fmt::format("params.{}", name), "must be finite");
  }
  return value;
}

tl::expected<std::string, ControlError> string_field(const json& object, std::string_view name,
                                                     std::string_view shown) {
  const auto found = object.find(name);
  if (found == object.end()) {
    return missing(shown);
  }
  if (!found->is_string() || found->get_ref<const std::string&>().empty()) {
    return bad(shown, "must be a non-empty string");
  }
  return found->get<std::string>();
}

Result parse_inject(const json& object) {
  coordinator::Task task;
  auto id = int_field(object, "id", 0, 99, std::nullopt);
  if (!id) {
    return tl::make_unexpected(id.error());
  }
  task.id = *id;
  auto kind_name = string_field(object, "kind", "kind");
  if (!kind_name) {
    return tl::make_unexpected(kind_name.error());
  }
  const auto kind = coordinator::task_kind_from_string(*kind_name);
  if (!kind) {
    return bad("kind", fmt::format("unknown task kind \"{}\"", *kind_name));
  }
  task.kind = *kind;
  const json empty = json::object();
  const json* params = &empty;
  if (const auto found = object.find("params"); found != object.end()) {
    if (!found->is_object()) {
      return bad("params", "must be an object");
    }
    params = &*found;
  }
  using coordinator::TaskKind;
  switch (task.kind) {
    case TaskKind::Mark:
    case TaskKind::PassTo: {
      auto unum = int_field(*params, "unum", 1, 11, std::nullopt);
      if (!unum) {
        if (unum.error().code == "control.missing_field") {
          return missing("params.unum");
        }
        return bad("params.unum", "must be an integer in 1..11");
      }
      task.params.unum = *unum;
      break;
    }
    case TaskKind::Guard:
    case TaskKind::Goto: {
      auto x = number_field(*params, "x");
      if (!x) {
        return tl::make_unexpected(x.error());
      }
      auto y = number_field(*params, "y");
      if (!y) {
        return tl::make_unexpected(y.error());
      }
      task.params.point = {*x, *y};
      if (task.kind == TaskKind::Guard) {
        auto radius = number_field(*params, "radius");
        if (!radius) {
          return tl::make_unexpected(radius.error());
        }
        if (*radius <= 0.0) {
          return bad("params.radius", "must be positive");
        }
        task.params.radius = *radius;
      }
      break;
    }
    case TaskKind::Formation:
    case TaskKind::Play: {
      auto name = string_field(*params, "name", "params.name");
      if (!name) {
        return tl::make_unexpected(name.error());
      }
      task.params.name = *name;
      break;
    }
    case TaskKind::Intercept:
    case TaskKind::DefendGoal:
      break;
  }
  constexpr int kIntMax = std::numeric_limits<int>::max();
  auto priority = int_field(object, "priority", -kIntMax, kIntMax, 0);
  if (!priority) {
    return tl::make_unexpected(priority.error());
  }
  task.priority = *priority;
  auto deadline = int_field(object, "deadline_cycles", 0, kIntMax, 0);
  if (!deadline) {
    return tl::make_unexpected(deadline.error());
  }
  task.deadline_cycles = *deadline;
  auto needed = int_field(object, "robots_needed", 1, 11, 1);
  if (!needed) {
    return tl::make_unexpected(needed.error());
  }
  task.robots_needed = *needed;
  return InjectTask{task};
}

Result parse_goal(const json& object) {
  auto kind = string_field(object, "kind", "kind");
  if (!kind) {
    return tl::make_unexpected(kind.error());
  }
  SetGoal goal;
  if (*kind == "formation") {
    goal.kind = SetGoal::Kind::Formation;
  } else if (*kind == "play") {
    goal.kind = SetGoal::Kind::Play;
  } else {
    return bad("kind", "must be \"formation\" or \"play\"");
  }
  auto name = string_field(object, "name", "name");
  if (!name) {
    return tl::make_unexpected(name.error());
  }
  goal.name = *name;
  return goal;
}

Result parse_comm(const json& object) {
  const auto found = object.find("layers");
  if (found == object.end()) {
    return missing("layers");
  }
  if (!found->is_array()) {
    return bad("layers", "must be an array of layer names");
  }
  SetComm comm;
  for (const auto& layer : *found) {
    if (!layer.is_string() ||
        std::find(std::begin(kLayers), std::end(kLayers), layer.get<std::string>()) ==
            std::end(kLayers)) {
      return bad("layers",
                 "each must be one of \"controller\", \"sequencer\", \"deliberator\", "
                 "\"coordinator\"");
    }
    comm.layers.insert(layer.get<std::string>());
  }
  return comm;
}

}  // namespace

tl::expected<ControlMessage, ControlError> parse_control(std::string_view line) {
  json object = json::parse(line, nullptr, false);
  if (object.is_discarded()) {
    return tl::make_unexpected(ControlError{"control.bad_json", "not a JSON text"});
  }
  if (!object.is_object()) {
    return tl::make_unexpected(ControlError{"control.not_an_object", "not a JSON object"});
  }
  auto type = string_field(object, "type", "type");
  if (!type) {
    return tl::make_unexpected(type.error());
  }
  if (*type == "inject_task") {
    return parse_inject(object);
  }
  if (*type == "cancel_task") {
    auto id = int_field(object, "id", 0, 99, std::nullopt);
    if (!id) {
      return tl::make_unexpected(id.error());
    }
    return CancelTask{*id};
  }
  if (*type == "set_goal") {
    return parse_goal(object);
  }
  if (*type == "set_comm") {
    return parse_comm(object);
  }
  if (*type == "shutdown") {
    return Shutdown{};
  }
  return tl::make_unexpected(
      ControlError{"control.unknown_type", fmt::format("unknown type \"{}\"", *type)});
}

}  // namespace hamr::agent::telemetry
