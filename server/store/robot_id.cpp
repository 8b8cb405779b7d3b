#include "server/store/robot_id.hpp"

#include <charconv>

namespace hamr::server::store {

std::string RobotId::str() const { return side + "-" + std::to_string(unum); }

std::optional<RobotId> RobotId::parse(std::string_view text) {
  const auto dash = text.find('-');
  if (dash == std::string_view::npos) return std::nullopt;
  const auto side = text.substr(0, dash);
  if (side != "left" && side != "right") return std::nullopt;
  const auto digits = text.substr(dash + 1);
  int unum = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), unum);
  if (ec != std::errc{} || end != digits.data() + digits.size() || digits.empty() ||
      digits.front() == '0' || unum < 1 || unum > 11) {
    return std::nullopt;
  }
  return RobotId{std::string(side), unum};
}

}  // namespace hamr::server::store
