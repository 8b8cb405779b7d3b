#include "agent/robot/robot_loop.hpp"

#include <spdlog/spdlog.h>

#include "agent/net/cycle_pacer.hpp"

namespace hamr::agent::robot {

std::string_view to_string(ExitReason reason) {
  switch (reason) {
    case ExitReason::TimeOver:
      return "time_over";
    case ExitReason::Shutdown:
      return "shutdown";
    case ExitReason::Stopped:
      return "stopped";
    case ExitReason::ServerSilent:
      return "server_silent";
    case ExitReason::SocketError:
      return "socket_error";
  }
  return "socket_error";
}

ExitReason run_robot(net::ServerConnection& connection, Robot& robot,
                     telemetry::ControlReader* control, const std::atomic<bool>& stop,
                     LoopOptions options) {
  for (const auto& message : connection.init_messages()) {
    robot.absorb(message);
  }
  const auto& server = connection.info().server();
  net::CyclePacer pacer(server && server->synch_mode);
  auto last_heard = std::chrono::steady_clock::now();
  const auto leave = [&](ExitReason reason) {
    if (reason == ExitReason::Shutdown || reason == ExitReason::Stopped) {
      (void)connection.bye();
    }
    return reason;
  };
  while (true) {
    if (stop.load()) {
      return leave(ExitReason::Stopped);
    }
    if (control != nullptr) {
      for (const auto& line : control->take_lines()) {
        robot.control(line);
      }
      if (robot.shutdown_requested()) {
        return leave(ExitReason::Shutdown);
      }
    }
    auto incoming = connection.receive(options.stop_check);
    if (!incoming) {
      const auto kind = incoming.error().kind;
      if (kind == net::NetErrorKind::Silent || kind == net::NetErrorKind::Interrupted) {
        if (std::chrono::steady_clock::now() - last_heard > options.silence_timeout) {
          spdlog::error("server silent for {} ms", options.silence_timeout.count());
          return ExitReason::ServerSilent;
        }
        continue;
      }
      spdlog::error("socket: {}", incoming.error().detail);
      return ExitReason::SocketError;
    }
    last_heard = std::chrono::steady_clock::now();
    if (!incoming->message) {
      spdlog::warn("skipped server message ({}): {:.120}", incoming->message.error().message,
                   incoming->text);
      continue;
    }
    const auto& message = *incoming->message;
    if (std::holds_alternative<rcss::sensors::Error>(message)) {
      spdlog::warn("server error: {}", incoming->text);
    }
    robot.absorb(message);
    if (robot.time_over()) {
      return ExitReason::TimeOver;
    }
    if (!pacer.on_message(message)) {
      continue;
    }
    const CycleOutput output = robot.decide();
    // In synchronous mode `(done)` rides in the commands' datagram.
    auto sent = pacer.synchronous() ? connection.send_with_done(output.commands)
                                    : connection.send(output.commands);
    if (!sent) {
      spdlog::error("send: {}", sent.error().detail);
      return ExitReason::SocketError;
    }
    // The cycle's telemetry goes out together, after the commands.
    robot.flush_telemetry();
  }
}

}  // namespace hamr::agent::robot
