#pragma once

#include <string_view>
#include <variant>

#include <tl/expected.hpp>

#include "rcss/sensors/fullstate.hpp"
#include "rcss/sensors/hear.hpp"
#include "rcss/sensors/replies.hpp"
#include "rcss/sensors/see.hpp"
#include "rcss/sensors/sense_body.hpp"
#include "rcss/sensors/sensor_error.hpp"

namespace hamr::rcss::sensors {

// Everything a player or coach client can receive from the simulator.
using ServerMessage =
    std::variant<See, SenseBody, Hear, Fullstate, PlayerInitReply, ReconnectReply,
                 CoachInitReply, Think, Ok, Error, Warning, ChangePlayerType, Score,
                 ServerParamMessage, PlayerParamMessage, PlayerTypeMessage>;

// Reads one datagram from the simulator (trailing NULs ignored) into its
// typed form, dispatching on the head. Fails for a text that is not one
// S-expression within sexpr::ReadLimits' defaults (8192 bytes, 32 levels),
// an unknown head, or a malformed message. Never throws; never crashes on any
// input; time and memory are linear in the text length.
[[nodiscard]] tl::expected<ServerMessage, SensorError> parse_server_message(
    std::string_view text);

}  // namespace hamr::rcss::sensors
