#include "server/api/task_request.hpp"

#include <fmt/format.h>

#include <limits>
#include <vector>

#include "agent/coordinator/task.hpp"
#include "agent/sequencer/formation.hpp"
#include "agent/sequencer/play_type.hpp"
#include "server/api/field_reader.hpp"

namespace hamr::server::api {
namespace {

using nlohmann::json;
using agent::coordinator::TaskKind;

constexpr std::int64_t kIntMax = std::numeric_limits<int>::max();

std::optional<rcss::Side> parse_side(std::string_view text) {
  if (text == "left") {
    return rcss::Side::Left;
  }
  if (text == "right") {
    return rcss::Side::Right;
  }
  return std::nullopt;
}

// Fills `out` with the params `kind` needs, recording what is missing/wrong.
void parse_params(const json& params, TaskKind kind, json& out, std::vector<FieldError>& errors) {
  FieldReader reader(params, "params", errors);
  const auto require = [&](std::string_view name) {
    if (!reader.has(name)) {
      reader.fail(name, "required for this kind");
      return false;
    }
    return true;
  };
  switch (kind) {
    case TaskKind::Mark:
    case TaskKind::PassTo:
      reader.reject_unknown({"unum"});
      if (require("unum")) {
        if (auto unum = reader.integer("unum", 1, 11)) {
          out["unum"] = *unum;
        }
      }
      break;
    case TaskKind::Guard:
    case TaskKind::Goto: {
      if (kind == TaskKind::Guard) {
        reader.reject_unknown({"x", "y", "radius"});
      } else {
        reader.reject_unknown({"x", "y"});
      }
      for (const std::string_view axis : {"x", "y"}) {
        if (require(axis)) {
          if (auto value = reader.number(axis)) {
            out[std::string(axis)] = *value;
          }
        }
      }
      if (kind == TaskKind::Guard && require("radius")) {
        if (auto radius = reader.number("radius")) {
          if (*radius > 0.0) {
            out["radius"] = *radius;
          } else {
            reader.fail("radius", "must be positive");
          }
        }
      }
      break;
    }
    case TaskKind::Formation:
    case TaskKind::Play:
      reader.reject_unknown({"name"});
      if (require("name")) {
        if (auto name = reader.string("name")) {
          const bool known = kind == TaskKind::Formation
                                 ? agent::sequencer::formation_from_string(*name).has_value()
                                 : agent::sequencer::play_type_from_string(*name).has_value();
          if (known) {
            out["name"] = *name;
          } else {
            reader.fail("name", kind == TaskKind::Formation
                                    ? "must be one of 4-2-4, 4-4-2, 4-3-3, 3-3-4, 2-4-4, kickoff"
                                    : "must be a play type such as RECLAIM_BALL, DRIVE, SCORING");
          }
        }
      }
      break;
    case TaskKind::Intercept:
    case TaskKind::DefendGoal:
      reader.reject_unknown({});
      break;
  }
}

}  // namespace

tl::expected<TaskRequest, ApiError> parse_task_request(const json& body) {
  if (!body.is_object()) {
    return tl::make_unexpected(
        ApiError::invalid({{"body", fmt::format("must be an object, not {}", body.type_name())}}));
  }
  std::vector<FieldError> errors;
  FieldReader reader(body, "", errors);
  reader.reject_unknown(
      {"side", "kind", "params", "priority", "deadline_cycles", "robots_needed", "robot"});
  TaskRequest request;
  std::optional<rcss::Side> side;
  if (auto name = reader.string("side")) {
    side = parse_side(*name);
    if (!side) {
      reader.fail("side", "must be left or right");
    }
  }
  if (auto robot = reader.string("robot")) {
    request.robot = store::RobotId::parse(*robot);
    if (!request.robot) {
      reader.fail("robot", "must be left-N or right-N with N in 1..11");
    } else if (side && *side != parse_side(request.robot->side)) {
      reader.fail("robot", "must be a robot of the given side");
    } else {
      side = parse_side(request.robot->side);
    }
  }
  if (side) {
    request.side = *side;
  } else if (!reader.has("side") && !reader.has("robot")) {
    reader.fail("side", "required (left or right)");
  }
  std::optional<TaskKind> kind;
  if (auto name = reader.string("kind")) {
    kind = agent::coordinator::task_kind_from_string(*name);
    if (kind) {
      request.kind = *name;
    } else {
      reader.fail("kind",
                  "must be one of mark, guard, goto, intercept, defend_goal, pass_to, formation, "
                  "play");
    }
  } else if (!reader.has("kind")) {
    reader.fail("kind", "required");
  }
  const json* params = reader.object("params");
  if (kind) {
    const json empty = json::object();
    parse_params(params != nullptr ? *params : empty, *kind, request.params, errors);
  }
  if (auto priority = reader.integer("priority", -kIntMax, kIntMax)) {
    request.priority = static_cast<int>(*priority);
  }
  if (auto deadline = reader.integer("deadline_cycles", 0, kIntMax)) {
    request.deadline_cycles = static_cast<int>(*deadline);
  }
  if (auto needed = reader.integer("robots_needed", 1, 11)) {
    request.robots_needed = static_cast<int>(*needed);
  }
  if (!errors.empty()) {
    return tl::make_unexpected(ApiError::invalid(std::move(errors)));
  }
  return request;
}

std::string TaskRequest::inject_line(int id) const {
  const json line = {{"type", "inject_task"},         {"id", id},
                     {"kind", kind},                  {"params", params},
                     {"priority", priority},          {"deadline_cycles", deadline_cycles},
                     {"robots_needed", robots_needed}};
  return line.dump();
}

std::string cancel_line(int id) { return json{{"type", "cancel_task"}, {"id", id}}.dump(); }

}  // namespace hamr::server::api
