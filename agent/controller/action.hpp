#pragma once

#include "agent/controller/channel.hpp"
#include "agent/controller/commands.hpp"

#include <optional>
#include <string>

namespace hamr::agent::controller {

// What a behavior wants the robot to do this cycle: at most one command per
// actuator channel. A plain value (copyable, no shared state); an empty
// Action means "nothing to do".
struct Action {
  std::optional<BodyCommand> body;
  std::optional<TurnNeck> neck;
  std::optional<ChangeView> view;
  std::optional<Say> say;
  std::optional<PointCommand> point;

  // True when `channel` carries a command.
  [[nodiscard]] bool has(Channel channel) const;
  // True when no channel carries a command.
  [[nodiscard]] bool empty() const;
  // Replaces this action's command on `channel` with `other`'s (clearing it
  // when `other` has none there). Other channels are untouched.
  void take(Channel channel, const Action& other);
  // The commands in RCSS player syntax, channel order body, neck, view,
  // point, say, e.g. `(dash 80 0)(turn_neck 30)(say "eBj403-33")`; "" if empty.
  // Numbers are printed as rcssserver prints them (%g).
  [[nodiscard]] std::string to_rcss() const;

  bool operator==(const Action&) const = default;
};

}  // namespace hamr::agent::controller
