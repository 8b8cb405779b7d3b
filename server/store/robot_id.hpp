#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace hamr::server::store {

// A robot slot of a match as the API names it: "left-7", "right-3".
// A plain value type.
struct RobotId {
  std::string side;  // "left" or "right"
  int unum = 0;      // 1..11

  // "left-7".
  [[nodiscard]] std::string str() const;

  // Parses "left-7" / "right-11"; nullopt for anything else (unum outside 1..11).
  [[nodiscard]] static std::optional<RobotId> parse(std::string_view text);

  friend bool operator==(const RobotId&, const RobotId&) = default;
  friend auto operator<=>(const RobotId&, const RobotId&) = default;
};

}  // namespace hamr::server::store
