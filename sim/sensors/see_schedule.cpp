#include "sim/sensors/see_schedule.hpp"

#include "rcss/geometry/angles.hpp"

namespace hamr::sim::sensors {

bool SeeSchedule::is_see_due(int slot, const world::Player& player) {
  int& count = counts_[static_cast<std::size_t>(slot)];
  ++count;
  if (count < see_interval(player)) {
    return false;
  }
  count = 0;
  return true;
}

void SeeSchedule::reset(int slot) { counts_[static_cast<std::size_t>(slot)] = 0; }

int see_interval(const world::Player& player) {
  int interval = 0;
  switch (player.view_width) {
    case world::ViewWidth::Narrow:
      interval = player.synch_see ? 1 : 2;
      break;
    case world::ViewWidth::Normal:
      interval = player.synch_see ? 2 : 4;
      break;
    case world::ViewWidth::Wide:
      interval = player.synch_see ? 3 : 8;
      break;
  }
  if (!player.synch_see && player.view_quality == world::ViewQuality::Low) {
    interval /= 2;
  }
  return interval;
}

double visible_angle(const rcss::params::ServerParams& params, const world::Player& player) {
  const double base = rcss::geometry::deg_to_rad(params.visible_angle);
  switch (player.view_width) {
    case world::ViewWidth::Narrow:
      return player.synch_see ? base * (2.0 / 3.0) : base / 2.0;
    case world::ViewWidth::Normal:
      return player.synch_see ? base * (4.0 / 3.0) : base;
    case world::ViewWidth::Wide:
      break;
  }
  return player.synch_see ? base * (6.0 / 3.0) : base * 2.0;
}

}  // namespace hamr::sim::sensors
