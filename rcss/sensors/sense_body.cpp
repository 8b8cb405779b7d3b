#include "rcss/sensors/sense_body.hpp"

namespace hamr::rcss::sensors {

tl::expected<SenseBody, SensorError> parse_sense_body(const sexpr::Value&) {
  return tl::unexpected(SensorError{"not implemented"});
}

}  // namespace hamr::rcss::sensors
