#include "rcss/sensors/fullstate.hpp"

namespace hamr::rcss::sensors {

tl::expected<Fullstate, SensorError> parse_fullstate(const sexpr::Value&) {
  return tl::unexpected(SensorError{"not implemented"});
}

}  // namespace hamr::rcss::sensors
