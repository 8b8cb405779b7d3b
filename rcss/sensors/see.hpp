#pragma once

#include <optional>
#include <string>
#include <vector>

#include <tl/expected.hpp>

#include "rcss/sensors/sensor_error.hpp"
#include "rcss/sexpr/document.hpp"

namespace hamr::rcss::sensors {

// What kind of object a `see` entry names.
enum class ObjectKind { Flag, Goal, Ball, Player, Line };

// One entry of a `see` message (spec §3.1.3), every form: high quality
// `(NAME DIST DIR [DISTCHG DIRCHG [BODY [HEAD]]] [POINT] [t|k])`, the
// no-number and no-team player forms, lines, close objects `(B)` `(F)` `(G)`
// `(P)`, and low quality `(NAME DIR)`. Fields the message did not carry are
// empty. A plain value type.
struct SeenObject {
  ObjectKind kind = ObjectKind::Flag;
  // `(B)`, `(F)`, `(G)`, `(P)`: out of view but within visible_distance.
  bool close = false;
  // The name's atoms joined by single spaces, as the landmark tables spell
  // them: "f r t 30", "g l", "l b", "b", "p", "F"; a player's team is not
  // part of it. Long names of protocol versions < 6 ("flag c") are kept too.
  std::string name;
  std::optional<std::string> team;  // players: team name without quotes
  std::optional<int> unum;          // players with a known number
  bool goalie = false;              // players seen with the `goalie` marker
  std::optional<double> distance;
  std::optional<double> direction;
  std::optional<double> dist_change;
  std::optional<double> dir_change;
  std::optional<double> body_direction;  // players: body relative to our head
  std::optional<double> head_direction;  // players: head relative to our head
  std::optional<double> point_direction; // players pointing an arm
  bool tackling = false;                 // trailing `t`
  bool kicking = false;                  // trailing `k`

  friend bool operator==(const SeenObject&, const SeenObject&) = default;
};

// `(see TIME OBJ …)`: one visual sensor message. A plain value type.
struct See {
  int time = 0;
  std::vector<SeenObject> objects;
  friend bool operator==(const See&, const See&) = default;
};

// Reads a parsed `(see …)` expression. Fails on a wrong head, a missing or
// non-integer time, or an object whose name or numbers do not match any
// form of §3.1.3. Never throws.
[[nodiscard]] tl::expected<See, SensorError> parse_see(sexpr::Node message);

}  // namespace hamr::rcss::sensors
