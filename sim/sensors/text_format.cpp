#include "sim/sensors/text_format.hpp"

namespace hamr::sim::sensors {

std::string_view view_width_name(world::ViewWidth width) {
  switch (width) {
    case world::ViewWidth::Narrow:
      return "narrow";
    case world::ViewWidth::Wide:
      return "wide";
    case world::ViewWidth::Normal:
      break;
  }
  return "normal";
}

std::string_view view_quality_name(world::ViewQuality quality) {
  return quality == world::ViewQuality::High ? "high" : "low";
}

const std::string& shown_team_name(const world::World& world, rcss::Side side,
                                   std::optional<rcss::Side> viewer_side) {
  if (viewer_side && *viewer_side != side) {
    const std::string& fixed =
        side == rcss::Side::Left ? world.params.fixed_teamname_l : world.params.fixed_teamname_r;
    if (!fixed.empty()) {
      return fixed;
    }
  }
  return world.team(side).name;
}

void append_player_name(std::string& out, const world::World& world, const world::Player& p,
                        std::optional<rcss::Side> viewer_side, bool long_name) {
  const std::string& team = shown_team_name(world, p.side, viewer_side);
  if (long_name) {
    out += "(player ";
    out += team;
    append_sp_int(out, p.unum);
    out.push_back(')');
    return;
  }
  out += "(p \"";
  out += team;
  out += "\" ";
  append_int(out, p.unum);
  if (p.goalie) {
    out += " goalie";
  }
  out.push_back(')');
}

}  // namespace hamr::sim::sensors
