#pragma once

#include <nlohmann/json.hpp>

namespace hamr::cli::watch {

// A frame message for the watch tests: both goalies, a two-digit left player,
// players on each half, a right player off the pitch (clamped to the corner)
// and the ball just right of the halfway line, at cycle 123 with score 1:0.
inline nlohmann::json crafted_frame() {
  return nlohmann::json::parse(R"({"type":"frame","match":1,"cycle":123,"play_mode":"play_on",
    "score":{"left":1,"right":0},"ball":{"x":1.2,"y":-3.4,"vx":0.1,"vy":0.0},
    "players":[
      {"side":"left","unum":1,"x":-50.0,"y":0.0,"body":0.0,"neck":0.0,"goalie":true,"stamina":8000.0},
      {"side":"left","unum":10,"x":-10.0,"y":-20.0,"goalie":false},
      {"side":"left","unum":7,"x":20.0,"y":15.0,"goalie":false},
      {"side":"right","unum":1,"x":50.0,"y":1.0,"goalie":true},
      {"side":"right","unum":9,"x":-30.0,"y":10.0,"goalie":false},
      {"side":"right","unum":11,"x":53.5,"y":36.0,"goalie":false}]})");
}

}  // namespace hamr::cli::watch
