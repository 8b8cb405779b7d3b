#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "rcss/side.hpp"

namespace hamr::server::match {

// A match's life: starting -> running -> finished | failed | stopped
// (aborted: the manager itself went away, set by whoever restores history).
enum class MatchStatus { Starting, Running, Finished, Failed, Aborted, Stopped };

// A robot process's life (the contract's robot "state").
enum class RobotState { Starting, Running, Exited, Killed };

// "starting", "running", ... as in the contract.
const char* to_string(MatchStatus status);
const char* to_string(RobotState state);
// "left" / "right".
const char* side_name(rcss::Side side);

// How a robot process ended, and in which match cycle.
struct RobotExit {
  std::optional<int> code;
  std::optional<int> signal;
  int cycle = 0;
};

// Where a player stands on the pitch (metres, the monitor's frame).
struct FramePosition {
  double x = 0.0;
  double y = 0.0;
};

// A copy of one robot's state (the contract's robot object minus the task,
// which the API derives from telemetry).
struct RobotInfo {
  std::string id;  // "left-7"
  rcss::Side side = rcss::Side::Left;
  int unum = 0;
  std::string team;
  bool goalie = false;
  RobotState state = RobotState::Starting;
  std::optional<int> pid;
  int restarts = 0;
  bool killed_by_request = false;
  std::optional<RobotExit> exit;
  int last_cycle = 0;
  // From the last monitor frame that showed the robot.
  std::optional<double> stamina;
  std::optional<FramePosition> position;
  // Its stderr log; for an external team's robots, the team command's log.
  std::filesystem::path log;
  // Set while a restart waits for the next stoppage (the servers refuse a
  // reconnect during play_on): why it waits. One process is started then.
  std::optional<std::string> restart_pending;
};

// A copy of a match's state (the parts of the contract's match object the
// runner knows; config and created_at are the API's).
struct MatchInfo {
  long long id = 0;
  MatchStatus status = MatchStatus::Starting;
  std::optional<std::chrono::system_clock::time_point> started_at;
  std::optional<std::chrono::system_clock::time_point> ended_at;
  int left_score = 0;
  int right_score = 0;
  int cycle = 0;
  std::string play_mode = "before_kick_off";
  std::optional<std::string> error;
  std::uint16_t player_port = 0;
  std::uint16_t trainer_port = 0;
  std::uint16_t coach_port = 0;
  // The server's seed; none for a server that takes none (server_takes_seed).
  std::optional<std::uint32_t> seed;
};

}  // namespace hamr::server::match
