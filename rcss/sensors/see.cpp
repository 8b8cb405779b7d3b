#include "rcss/sensors/see.hpp"

namespace hamr::rcss::sensors {

tl::expected<See, SensorError> parse_see(const sexpr::Value&) {
  return tl::unexpected(SensorError{"not implemented"});
}

}  // namespace hamr::rcss::sensors
