// hamr-agent: one HAMR robot on an RCSS server (hamr-sim or rcssserver).
// Control JSON lines on stdin, telemetry JSON lines on stdout, logs on
// stderr. With --coach, the team's online coach instead: it chooses the
// heterogeneous player types, reports them as one JSON line and leaves.
// See docs/agent.md.
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <fcntl.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "agent/architecture_names.hpp"
#include "agent/coach/online_coach.hpp"
#include "agent/net/server_connection.hpp"
#include "agent/robot/architecture.hpp"
#include "agent/robot/robot.hpp"
#include "agent/robot/robot_loop.hpp"
#include "agent/sequencer/formation.hpp"
#include "agent/telemetry/control_reader.hpp"
#include "agent/telemetry/telemetry.hpp"

namespace {

std::atomic<bool> g_stop{false};

extern "C" void on_signal(int /*signal*/) { g_stop.store(true); }

constexpr int kExitServerSilent = 2;
constexpr int kExitNoConnection = 3;

}  // namespace

int main(int argc, char** argv) {
  using namespace hamr::agent;
  CLI::App app{"hamr-agent: one HAMR robot speaking the RCSS player protocol"};
  net::ConnectOptions connect;
  std::string arch = "hamr";
  std::optional<std::string> comm_layers;
  std::optional<std::string> formation;
  unsigned seed = 1;
  int silence_ms = 10000;
  std::size_t telemetry_capacity = telemetry::Telemetry::kDefaultCapacity;
  int telemetry_flush_ms = static_cast<int>(telemetry::Telemetry::kDefaultFlushInterval.count());
  bool no_control = false;
  std::string control_path;
  std::string log_level = "info";
  int reconnect = 0;
  bool coach = false;
  std::string transport = std::string(net::to_string(connect.transport));
  app.add_option("--transport", transport,
                 "How to reach the server: udp (host:port, any RCSS server) or local (hamr-sim's "
                 "AF_UNIX datagram socket named hamr-rcss:PORT in the abstract namespace; --host "
                 "is ignored)")
      ->check([](const std::string& name) {
        const auto parsed = net::parse_transport(name);
        return parsed ? std::string() : parsed.error();
      })
      ->capture_default_str();
  app.add_option("--host", connect.host, "Server host (udp only)")->capture_default_str();
  app.add_option("--port", connect.port, "Server player port")->capture_default_str();
  app.add_option("--team", connect.team, "Team name (1-15 of [A-Za-z0-9+_-])")
      ->capture_default_str();
  app.add_flag("--goalie", connect.goalie, "Connect as the goalie");
  app.add_flag("--coach", coach,
               "Be the team's online coach on --port (the server's olcoach_port): choose the "
               "team's player types before the kick-off, print them as one JSON line, leave");
  std::string arch_help = "Architecture:";
  for (const auto& known : hamr::architectures::kArchitectures) {
    arch_help += fmt::format("\n  {:<9} {}", known.name, known.description);
  }
  app.add_option("--arch", arch, arch_help)
      ->check([](const std::string& name) {
        const auto found = robot::find_architecture(name);
        return found ? std::string() : found.error();
      })
      ->capture_default_str();
  app.add_option("--comm-layers", comm_layers,
                 "Layers allowed to talk, comma-separated, or none (lma: any of "
                 "deliberator,sequencer,controller, default all; hamr: coordinator; reactive "
                 "never talks)");
  app.add_option("--formation", formation,
                 "The team's formation from the first decision on, as a set_goal control line "
                 "would set it (4-2-4, 4-4-2, 4-3-3, 3-3-4, 2-4-4)")
      ->check([](const std::string& name) {
        return sequencer::formation_from_string(name) ? std::string()
                                                      : "not a formation: " + name;
      });
  app.add_option("--seed", seed, "Seed for anything random in the robot")->capture_default_str();
  app.add_option("--version", connect.version, "Player protocol version")->capture_default_str();
  app.add_option("--reconnect", reconnect, "Reconnect as this uniform number (1-11)")
      ->check(CLI::Range(1, 11));
  app.add_option("--silence-timeout-ms", silence_ms,
                 "Exit when the server has been silent this long")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--telemetry-capacity", telemetry_capacity,
                 "Events buffered before telemetry drops (counted)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--telemetry-flush-ms", telemetry_flush_ms,
                 "Write telemetry at most this often (0: every cycle, by the deciding thread; more "
                 "saves writes, and a robot killed with SIGKILL loses up to this much of its "
                 "last events)")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  app.add_flag("--no-control", no_control, "Do not read control messages from stdin");
  app.add_option("--control", control_path,
                 "Read control messages from this file or FIFO instead of stdin");
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error or off")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  connect.transport = *net::parse_transport(transport);

  if (coach) {
    coach::CoachOptions options;
    options.transport = connect.transport;
    options.host = connect.host;
    options.port = connect.port;
    options.team = connect.team;
    auto report = coach::choose_player_types(options);
    if (!report) {
      std::cerr << "hamr-agent --coach: " << report.error() << "\n";
      return kExitNoConnection;
    }
    std::cout << coach::report_json(*report, options.team) << std::endl;
    return 0;
  }

  const robot::Architecture& architecture = **robot::find_architecture(arch);
  auto talking = architecture.default_talking;
  if (comm_layers) {
    auto parsed = robot::parse_comm_layers(architecture, *comm_layers);
    if (!parsed) {
      std::cerr << "--comm-layers: " << parsed.error() << "\n";
      return 1;
    }
    talking = std::move(*parsed);
  }
  for (const auto layer : talking) {
    if (!architecture.selectable_talking.contains(layer)) {
      std::cerr << "--comm-layers: " << coordinator::to_string(layer) << " never talks in "
                << architecture.name << " (it talks with "
                << robot::talking_names(architecture.selectable_talking) << ")\n";
    }
  }

  auto logger = spdlog::stderr_color_mt("hamr-agent");
  spdlog::set_default_logger(logger);
  spdlog::set_level(spdlog::level::from_str(log_level));
  if (reconnect > 0) {
    connect.reconnect_unum = reconnect;
  }

  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGTERM, &action, nullptr);
  sigaction(SIGINT, &action, nullptr);

  auto connection = net::ServerConnection::connect(connect);
  if (!connection) {
    spdlog::error("cannot join {}: {} ({})",
                  net::welcome_address(connect.transport, connect.host, connect.port),
                  net::to_string(connection.error().kind), connection.error().detail);
    return kExitNoConnection;
  }
  spdlog::info("joined as {} {} on server address {}",
               connection->welcome().side == hamr::rcss::Side::Left ? "left" : "right",
               connection->welcome().unum, connection->server_address());

  // Straight to descriptor 1: the loop's once-a-cycle flush writes the
  // cycle's lines itself when stdout is a pipe or a file (docs/telemetry.md).
  telemetry::Telemetry telemetry(std::make_unique<telemetry::FdSink>(STDOUT_FILENO), connect.team,
                                 telemetry_capacity, std::chrono::milliseconds(telemetry_flush_ms));
  robot::RobotConfig config;
  config.team = connect.team;
  config.goalie = connect.goalie;
  config.reconnect_unum = reconnect;
  config.coordinated = architecture.coordinated;
  config.talking = talking;
  const auto params = connection->info().server().value_or(hamr::rcss::params::ServerParams{});
  const auto& types = connection->info().types();
  const auto type = types.contains(0) ? types.at(0) : hamr::rcss::params::PlayerType{};
  robot::Robot player(config, architecture.make_layers(params, type), architecture.make_arbiter(),
                      telemetry);
  if (formation) {
    // Before the first decision, whatever the timing: a set_goal line comes
    // when the robot's loop next reads its control input (docs/telemetry.md).
    player.control(
        nlohmann::json{{"type", "set_goal"}, {"kind", "formation"}, {"name", *formation}}.dump());
  }
  std::unique_ptr<telemetry::ControlReader> control;
  int control_fd = -1;
  if (!control_path.empty()) {
    // Non-blocking so that opening a FIFO nobody writes to yet does not hang.
    control_fd = ::open(control_path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (control_fd < 0) {
      spdlog::error("cannot open control file {}", control_path);
      return kExitNoConnection;
    }
    control = std::make_unique<telemetry::ControlReader>(control_fd);
  } else if (!no_control) {
    control = std::make_unique<telemetry::ControlReader>(STDIN_FILENO);
  }
  const auto reason = robot::run_robot(
      *connection, player, control.get(), g_stop,
      robot::LoopOptions{std::chrono::milliseconds(silence_ms), std::chrono::milliseconds(100)});
  telemetry.emit("exit", player.world_model().time(), {{"reason", robot::to_string(reason)}});
  telemetry.finish(player.world_model().time(), {{"blocked", player.blocked_json()}});
  control.reset();
  if (control_fd >= 0) {
    ::close(control_fd);
  }
  spdlog::info("left: {} after {} cycles", robot::to_string(reason), player.cycles_decided());
  return reason == robot::ExitReason::ServerSilent ? kExitServerSilent : 0;
}
