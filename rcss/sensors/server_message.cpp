#include "rcss/sensors/server_message.hpp"

namespace hamr::rcss::sensors {

tl::expected<ServerMessage, SensorError> parse_server_message(std::string_view) {
  return tl::unexpected(SensorError{"not implemented"});
}

}  // namespace hamr::rcss::sensors
