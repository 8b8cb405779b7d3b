#pragma once

#include <optional>
#include <string>
#include <vector>

#include <tl/expected.hpp>

#include "rcss/commands/card.hpp"
#include "rcss/commands/view_mode.hpp"
#include "rcss/play_mode.hpp"
#include "rcss/sensors/sensor_error.hpp"
#include "rcss/sexpr/document.hpp"
#include "rcss/side.hpp"

namespace hamr::rcss::sensors {

// `(fullstate TIME …)` (spec §3.4), sent with sense_body when fullstate_l/r
// is on: the true global, unmirrored state. Versions 5–7 (`(ball …)`,
// `(l_1 …)` players) and 8+ (`((b) …)`, `((p l 1 [g] [TYPE]) …)`) are read.
// A plain value type.
struct Fullstate {
  int time = 0;
  // The pmode text: a play-mode name or `goalie_catch_ball_l|r`.
  std::string play_mode_name;
  std::optional<PlayMode> play_mode;  // empty for goalie_catch_ball_*
  commands::ViewQuality view_quality = commands::ViewQuality::High;
  commands::ViewWidth view_width = commands::ViewWidth::Normal;
  // v8+: kick dash turn catch move turn_neck change_view say [change_focus].
  std::vector<int> counts;

  // v8+ `(arm (movable M) (expires E) (target DIST DIR) (count N))`.
  struct Arm {
    int movable = 0;
    int expires = 0;
    double target_distance = 0.0;
    double target_direction = 0.0;
    int count = 0;
    friend bool operator==(const Arm&, const Arm&) = default;
  };
  std::optional<Arm> arm;

  // `(score A B)`: own team first (v8+); left, right for v5–7.
  std::optional<int> score_our;
  std::optional<int> score_opp;

  struct Ball {
    double x = 0.0;
    double y = 0.0;
    double vx = 0.0;
    double vy = 0.0;
    friend bool operator==(const Ball&, const Ball&) = default;
  };
  Ball ball;

  struct Player {
    Side side = Side::Left;
    int unum = 0;
    bool goalie = false;
    std::optional<int> type;
    double x = 0.0;
    double y = 0.0;
    double vx = 0.0;
    double vy = 0.0;
    double body = 0.0;  // degrees
    double neck = 0.0;  // degrees, relative to the body
    std::optional<double> arm_distance;
    std::optional<double> arm_direction;  // radians, as rcssserver prints it
    std::optional<double> focus_distance;   // v18+
    std::optional<double> focus_direction;  // v18+
    double stamina = 0.0;
    double effort = 0.0;
    double recovery = 0.0;
    std::optional<double> stamina_capacity;  // v13+
    bool tackling = false;       // `t`
    bool kicking = false;        // `k`
    bool foul_charged = false;   // `f`
    std::optional<commands::Card> card;  // `y` / `r`
    friend bool operator==(const Player&, const Player&) = default;
  };
  std::vector<Player> players;

  friend bool operator==(const Fullstate&, const Fullstate&) = default;
};

// Reads a parsed `(fullstate …)` expression. Fails on a wrong head, a bad
// time, a missing ball or a malformed entry. Never throws.
[[nodiscard]] tl::expected<Fullstate, SensorError> parse_fullstate(sexpr::Node message);

}  // namespace hamr::rcss::sensors
