#include "rcss/sensors/hear.hpp"

namespace hamr::rcss::sensors {

tl::expected<Hear, SensorError> parse_hear(const sexpr::Value&) {
  return tl::unexpected(SensorError{"not implemented"});
}

}  // namespace hamr::rcss::sensors
