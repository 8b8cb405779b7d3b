#pragma once

#include <chrono>
#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/command_line.hpp"
#include "cli/exit_code.hpp"
#include "cli/invocation.hpp"
#include "cli/net/transport.hpp"
#include "cli/net/url.hpp"

namespace hamr::cli {

namespace watch {
class KeyReader;
class WatchScreen;
}  // namespace watch

// hamrctl as a callable: parses the arguments, makes the call through a
// Transport, prints the answer on `out` (a table, or the JSON as it came
// with --json) or the error on `err`, and returns the exit status. main()
// wires the real network, environment and terminal; tests wire fakes. The
// App owns nothing but copies of those hooks; not thread-safe.
class App {
 public:
  // Makes the transport for the manager at `url` with the resolved token.
  using TransportFactory = std::function<std::unique_ptr<net::Transport>(
      const net::Url& url, const std::optional<std::string>& token,
      std::chrono::milliseconds timeout)>;
  using Clock = std::function<std::chrono::steady_clock::time_point()>;
  using Sleep = std::function<void(std::chrono::steady_clock::duration)>;

  struct Hooks {
    TransportFactory transport;
    Environment environment;
    // Whether `out` is a terminal (watch redraws in place, in colour).
    bool out_is_terminal = false;
    Clock clock = [] { return std::chrono::steady_clock::now(); };
    // Waits between the frames of a replay (tests advance their clock).
    Sleep sleep = [](std::chrono::steady_clock::duration wait) { std::this_thread::sleep_for(wait); };
    // Token files of a manager on this machine, tried in order when no
    // token is given and the URL is loopback (main: ./data/hamr-token,
    // scripts/run's when run from the repository).
    std::vector<std::string> local_token_files;
    // The keys of the terminal, for a replay drawn in place (main: stdin
    // when it is a terminal); empty or null: a replay just plays.
    std::function<std::unique_ptr<watch::KeyReader>()> open_keys;
  };

  // Shortest time between two watch redraws (at most 10 a second).
  static constexpr std::chrono::milliseconds kRedrawInterval{100};

  App(Hooks hooks, std::ostream& out, std::ostream& err);

  // Runs one command line (without the program name).
  [[nodiscard]] ExitCode run(const std::vector<std::string>& args);

 private:
  [[nodiscard]] ExitCode show(const Invocation& invocation, const net::ApiResponse& response);
  // `match start --wait`: the created match followed on the stream to its
  // final status (a progress line), then its summary. 0 when it finished,
  // 1 when it failed, was stopped or aborted, 6 when the stream was lost.
  [[nodiscard]] ExitCode wait_for_end(const Invocation& invocation, net::Transport& transport,
                                      const nlohmann::json& match);
  // View::Download: the body to its file, then one line saying where.
  [[nodiscard]] ExitCode download(const Invocation& invocation, net::Transport& transport);
  [[nodiscard]] ExitCode watch(const Invocation& invocation, net::Transport& transport,
                               const net::ApiResponse& match);
  // watch of a match that is over: its stored frames (GET …/frames) at
  // --speed times 10 cycles a second from --from or --from-event's cycle,
  // with the coordination lines of the stored history up to each frame,
  // drawn as the live view draws them.
  // On a terminal drawn in place, keys play, pause, change the speed and
  // seek (watch::ReplayControl); `last_cycle` is the match's.
  [[nodiscard]] ExitCode replay(const Invocation& invocation, net::Transport& transport,
                                watch::WatchScreen& screen, const std::function<void()>& draw,
                                int last_cycle);
  // The cycles of a match's goals, kills or task awards ("goal", "kill",
  // "award"), in order, or the exit status after printing why not.
  [[nodiscard]] tl::expected<std::vector<int>, ExitCode> event_cycles(const std::string& kind,
                                                                      int match,
                                                                      net::Transport& transport);
  // The cycle --from-event KIND[:N] names (the Nth goal, kill or task
  // award of the match), or the exit status after printing why not.
  [[nodiscard]] tl::expected<int, ExitCode> event_cycle(const Invocation& invocation,
                                                        net::Transport& transport);

  Hooks hooks_;
  std::ostream& out_;
  std::ostream& err_;
};

// The HAMR_URL / HAMR_TOKEN lookup of the real process environment.
[[nodiscard]] std::optional<std::string> process_environment(const std::string& name);

}  // namespace hamr::cli
