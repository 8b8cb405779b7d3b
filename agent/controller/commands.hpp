#pragma once

#include <string>
#include <variant>

namespace hamr::agent::controller {

// The RCSS player commands a behavior can ask for, one small value type each.
// Angles are degrees, relative to the body (kick, dash, tackle, catch, turn,
// turn_neck) or to the head (pointto), as the protocol defines them; the
// server clamps ranges, so these types do not.

struct Dash {
  double power = 0.0;
  double direction = 0.0;
  bool operator==(const Dash&) const = default;
};

struct Turn {
  double moment = 0.0;
  bool operator==(const Turn&) const = default;
};

struct Kick {
  double power = 0.0;
  double direction = 0.0;
  bool operator==(const Kick&) const = default;
};

struct Tackle {
  double direction = 0.0;
  // Intentional foul (`(tackle DIR on)`).
  bool foul = false;
  bool operator==(const Tackle&) const = default;
};

struct Catch {
  double direction = 0.0;
  bool operator==(const Catch&) const = default;
};

// Teleport, own-team frame; only legal before kick-off and after goals.
struct Move {
  double x = 0.0;
  double y = 0.0;
  bool operator==(const Move&) const = default;
};

// One of the commands that share the server's single body slot per cycle.
using BodyCommand = std::variant<Dash, Turn, Kick, Tackle, Catch, Move>;

struct TurnNeck {
  double angle = 0.0;
  bool operator==(const TurnNeck&) const = default;
};

enum class ViewWidth { Narrow, Normal, Wide };
enum class ViewQuality { High, Low };

struct ChangeView {
  ViewWidth width = ViewWidth::Normal;
  ViewQuality quality = ViewQuality::High;
  bool operator==(const ChangeView&) const = default;
};

// Text for `(say "TEXT")`; the Coordinator's codec produces legal text.
struct Say {
  std::string text;
  bool operator==(const Say&) const = default;
};

// Point the arm at a spot `distance` metres away in `direction`.
struct PointTo {
  double distance = 0.0;
  double direction = 0.0;
  bool operator==(const PointTo&) const = default;
};

// Lower the arm (`(pointto off)`).
struct PointOff {
  bool operator==(const PointOff&) const = default;
};

using PointCommand = std::variant<PointTo, PointOff>;

}  // namespace hamr::agent::controller
