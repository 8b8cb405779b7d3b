#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rcss/play_mode.hpp"
#include "rcss/side.hpp"

namespace hamr::server::match {

// One player as a monitor frame shows it (only players on the field).
struct FramePlayer {
  rcss::Side side = rcss::Side::Left;
  int unum = 0;
  double x = 0.0;
  double y = 0.0;
  // Degrees, as the monitor protocol sends them; neck relative to the body.
  double body = 0.0;
  double neck = 0.0;
  bool goalie = false;
  std::optional<double> stamina;
};

// The state of the pitch in one monitor `(show …)`: a plain value.
struct Frame {
  int cycle = 0;
  rcss::PlayMode play_mode = rcss::PlayMode::BeforeKickOff;
  std::string left_team;
  std::string right_team;
  int left_score = 0;
  int right_score = 0;
  double ball_x = 0.0;
  double ball_y = 0.0;
  double ball_vx = 0.0;
  double ball_vy = 0.0;
  std::vector<FramePlayer> players;
};

// The contract's WebSocket frame object:
// {"type":"frame","match":ID,"cycle":..,"play_mode":"play_on","score":{..},"ball":{..},"players":[..]}.
nlohmann::json frame_to_json(const Frame& frame, long long match_id);

}  // namespace hamr::server::match
