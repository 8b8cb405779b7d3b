#include "agent/robot/robot_loop.hpp"

#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <spdlog/spdlog.h>

#include "agent/net/cycle_pacer.hpp"
#include "agent/telemetry/control_message.hpp"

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
  // Control lines are applied just before a decision, so a line takes
  // effect in the decision of the first cycle whose (think) came after it
  // was written, and with that cycle's time (docs/telemetry.md); only a
  // shutdown is obeyed as soon as it is read.
  std::vector<std::string> control_lines;
  const auto apply_control = [&] {
    for (const auto& line : std::exchange(control_lines, {})) {
      robot.control(line);
    }
  };
  while (true) {
    if (stop.load()) {
      return leave(ExitReason::Stopped);
    }
    if (control != nullptr) {
      bool shutdown = false;
      for (auto& line : control->take_lines()) {
        const auto parsed = telemetry::parse_control(line);
        shutdown = shutdown || (parsed && std::holds_alternative<telemetry::Shutdown>(*parsed));
        control_lines.push_back(std::move(line));
      }
      if (shutdown) {
        apply_control();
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
    if (control != nullptr) {
      for (auto& line : control->take_lines_now()) {
        control_lines.push_back(std::move(line));
      }
      apply_control();
      if (robot.shutdown_requested()) {
        return leave(ExitReason::Shutdown);
      }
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
