#pragma once

#include <string_view>

namespace hamr::sim::physics {

// What a player command did, for the network layer to turn into a reply.
// `error`/`warning` hold rcssserver's token (e.g. "too_many_moves") that the
// client receives as `(error TOKEN)` / `(warning TOKEN)`; empty for none.
// Ignored commands (body slot already used this cycle, command not allowed in
// this play mode) get no reply unless `error` says otherwise.
struct CommandResult {
  enum class Status { Executed, Ignored };

  Status status = Status::Executed;
  std::string_view error;
  std::string_view warning;

  static CommandResult executed() { return {}; }
  static CommandResult ignored() { return {Status::Ignored, {}, {}}; }
  static CommandResult failed(std::string_view token) { return {Status::Ignored, token, {}}; }
  static CommandResult warned(std::string_view token) { return {Status::Executed, {}, token}; }

  bool was_executed() const { return status == Status::Executed; }
};

}  // namespace hamr::sim::physics
