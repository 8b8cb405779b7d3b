#pragma once

#include <atomic>
#include <chrono>
#include <string_view>

#include "agent/net/server_connection.hpp"
#include "agent/robot/robot.hpp"
#include "agent/telemetry/control_reader.hpp"

namespace hamr::agent::robot {

// Why a robot stopped playing.
enum class ExitReason {
  // The referee announced time_over (the match is over).
  TimeOver,
  // The manager sent {"type":"shutdown"}.
  Shutdown,
  // SIGTERM or SIGINT (the stop flag).
  Stopped,
  // No datagram from the server within the silence timeout.
  ServerSilent,
  // The socket failed.
  SocketError,
};

// "time_over", "shutdown", "stopped", "server_silent", "socket_error".
std::string_view to_string(ExitReason reason);

struct LoopOptions {
  // The server is presumed gone after this long without a datagram.
  std::chrono::milliseconds silence_timeout{10000};
  // How often the wait wakes to look at the stop flag.
  std::chrono::milliseconds stop_check{100};
};

// Plays one robot on `connection` until the match ends, the manager shuts
// it down, `stop` becomes true or the server falls silent: feeds the init
// messages and then every datagram to `robot` (unparsable ones are logged
// and skipped), decides when the CyclePacer says so, sends the commands
// (in synchronous mode with `(done)` in the same datagram) and flushes the
// cycle's telemetry; applies control lines from `control` (may be null)
// just before each decision, with what the descriptor holds then
// (ControlReader::take_lines_now), a shutdown as soon as it is read. Says `(bye)` on shutdown and stop. Every
// wait is a receive with a timeout; nothing spins.
ExitReason run_robot(net::ServerConnection& connection, Robot& robot,
                     telemetry::ControlReader* control, const std::atomic<bool>& stop,
                     LoopOptions options = {});

}  // namespace hamr::agent::robot
