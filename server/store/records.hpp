#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "server/store/robot_id.hpp"

namespace hamr::server::store {

// Inputs of the manager's own writes (Recorder). Plain value types.

// A match as POST /matches created it.
struct NewMatch {
  nlohmann::json config;  // the normalised create body, with the chosen seed
  std::int64_t seed = 0;
  std::string left_name;
  std::string left_architecture;
  std::string right_name;
  std::string right_architecture;
  int player_port = 0;
  int trainer_port = 0;
  int coach_port = 0;
  std::string created_at;  // ISO 8601 UTC, "2026-12-15T02:00:00Z"; empty: now
};

// A change to a match; unset fields keep their value.
struct MatchUpdate {
  // starting|running|finished|failed|aborted|stopped
  std::optional<std::string> status = std::nullopt;
  // ISO 8601 UTC; "now" stamps the current time
  std::optional<std::string> started_at = std::nullopt;
  std::optional<std::string> ended_at = std::nullopt;
  std::optional<int> left_score = std::nullopt;
  std::optional<int> right_score = std::nullopt;
  std::optional<int> cycle = std::nullopt;
  std::optional<std::string> play_mode = std::nullopt;
  std::optional<std::string> error = std::nullopt;
  // the ports the runner leased (or the external server's)
  std::optional<int> player_port = std::nullopt;
  std::optional<int> trainer_port = std::nullopt;
  std::optional<int> coach_port = std::nullopt;
};

// A robot slot of a match, created before its first process starts.
struct NewRobot {
  RobotId id;
  std::string team;
  bool goalie = false;
};

// A robot process that ended (waitpid result) at a server cycle.
struct ProcessExit {
  std::optional<int> code = std::nullopt;    // exit status, when it exited
  std::optional<int> signal = std::nullopt;  // signal number, when a signal ended it
  int cycle = 0;
  bool killed_by_request = false;  // the manager's kill endpoint sent the signal
};

// A task as POST /matches/{id}/tasks asked for it (the store picks the id).
struct NewTask {
  std::string side;  // "left" or "right"
  std::string kind;
  nlohmann::json params = nlohmann::json::object();
  int priority = 0;
  int deadline_cycles = 0;
  int robots_needed = 1;
  std::optional<std::string> robot = std::nullopt;  // "left-4": handed to that robot only
  int created_cycle = 0;
};

// A match history event the manager itself observed (goal, play mode, ...).
struct NewEvent {
  int cycle = 0;
  std::optional<RobotId> robot;
  std::string kind;
  nlohmann::json data = nlohmann::json::object();
};

}  // namespace hamr::server::store
