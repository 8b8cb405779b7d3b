#pragma once

#include <optional>

#include <tl/expected.hpp>

#include "rcss/commands/card.hpp"
#include "rcss/commands/view_mode.hpp"
#include "rcss/sensors/sensor_error.hpp"
#include "rcss/sexpr/document.hpp"
#include "rcss/side.hpp"

namespace hamr::rcss::sensors {

// `(sense_body TIME …)`: the body sensor (spec §3.2). Fields that exist only
// from some protocol version on are optional; the parser accepts the fields
// in any order and ignores unknown ones. A plain value type.
struct SenseBody {
  int time = 0;
  commands::ViewQuality view_quality = commands::ViewQuality::High;
  commands::ViewWidth view_width = commands::ViewWidth::Normal;
  double stamina = 0.0;
  double effort = 0.0;
  std::optional<double> stamina_capacity;  // v13+
  double speed = 0.0;
  std::optional<double> speed_direction;   // v6+, relative to the head
  std::optional<double> head_angle;        // v5+, relative to the body
  int kick_count = 0;
  int dash_count = 0;
  int turn_count = 0;
  int say_count = 0;
  std::optional<int> turn_neck_count;      // v5+
  std::optional<int> catch_count;          // v7+
  std::optional<int> move_count;           // v7+
  std::optional<int> change_view_count;    // v7+
  std::optional<int> change_focus_count;   // v18+

  // `(arm (movable M) (expires E) (target DIST DIR) (count N))`, v8+.
  struct Arm {
    int movable = 0;
    int expires = 0;
    double target_distance = 0.0;
    double target_direction = 0.0;
    int count = 0;
    friend bool operator==(const Arm&, const Arm&) = default;
  };
  std::optional<Arm> arm;

  // `(focus (target none|SIDE UNUM) (count N))`, v8+: the attentionto target.
  struct Focus {
    std::optional<Side> target_side;  // empty for `none`
    int target_unum = 0;
    int count = 0;
    friend bool operator==(const Focus&, const Focus&) = default;
  };
  std::optional<Focus> focus;

  // `(tackle (expires E) (count N))`, v8+.
  struct Tackle {
    int expires = 0;
    int count = 0;
    friend bool operator==(const Tackle&, const Tackle&) = default;
  };
  std::optional<Tackle> tackle;

  // `(collision none|(ball)|(player)|(post)…)`, v12+.
  struct Collision {
    bool ball = false;
    bool player = false;
    bool post = false;
    friend bool operator==(const Collision&, const Collision&) = default;
  };
  std::optional<Collision> collision;

  // `(foul (charged C) (card none|yellow|red))`, v14+.
  struct Foul {
    int charged = 0;
    std::optional<commands::Card> card;
    friend bool operator==(const Foul&, const Foul&) = default;
  };
  std::optional<Foul> foul;

  // `(focus_point DIST DIR)`, v18+.
  struct FocusPoint {
    double distance = 0.0;
    double direction = 0.0;
    friend bool operator==(const FocusPoint&, const FocusPoint&) = default;
  };
  std::optional<FocusPoint> focus_point;

  friend bool operator==(const SenseBody&, const SenseBody&) = default;
};

// Reads a parsed `(sense_body …)` expression. Fails on a wrong head, a
// malformed known field, or a missing view_mode, stamina, speed or kick,
// dash, turn, say counter. Never throws.
[[nodiscard]] tl::expected<SenseBody, SensorError> parse_sense_body(sexpr::Node message);

}  // namespace hamr::rcss::sensors
