#pragma once

#include <chrono>
#include <optional>
#include <string>

#include "cli/experiment_options.hpp"
#include "cli/net/transport.hpp"

namespace hamr::cli {

// Options every command takes.
struct GlobalOptions {
  std::string url = "http://127.0.0.1:8080";
  // From --token or HAMR_TOKEN; when neither, token_file is read.
  std::optional<std::string> token;
  std::optional<std::string> token_file;
  // Print the API's JSON (or text) as it came, for scripts.
  bool json = false;
  std::chrono::milliseconds timeout{10000};
};

// How a successful response is shown.
enum class View {
  MatchCreated,
  MatchList,
  MatchDetails,
  MatchStopping,
  RobotList,
  RobotKilled,
  RobotRestarted,
  // text/plain or text/csv bodies printed as they are (robot log, csv history).
  Text,
  TaskCreated,
  TaskList,
  TaskDetails,
  TaskCancelling,
  History,
  Summary,
  Health,
  // `team list`: the manager's named teams.
  TeamList,
  // The request fetches the match; then the stream is watched.
  Watch,
  // The answer's body goes to a file (Invocation::download).
  Download,
  // An answer with no body (204): Invocation::confirmation is printed.
  Confirmation,
  // An `experiment` command: Invocation::experiment says which view.
  Experiment,
};

// Where View::Download puts the body: `path`, gzip-compressed by the
// manager when `gzip`; `what` names it in the confirmation line.
struct DownloadOptions {
  std::string path;
  bool gzip = false;
  std::string what;
};

// `hamrctl watch` settings.
struct WatchOptions {
  int match = 0;
  // Stop after this many frames (0: until the match ends).
  int frames = 0;
  // No cursor movement and no colours: every redraw is appended.
  bool plain = false;
  // Redraw in place, without colours.
  bool no_color = false;
  // A match that is over is replayed at this many times 10 cycles a second,
  int speed = 1;
  // from this cycle,
  int from = 0;
  // or from the cycle of this event: goal, kill or award, ":N" for the Nth
  // (1 when left out); empty for none.
  std::string from_event;
};

// One parsed command line: the call to make and how to show its answer.
struct Invocation {
  GlobalOptions globals;
  net::ApiRequest request;
  View view = View::Health;
  // For View::History: events, utilities, bids, awards or messages.
  std::string history_kind;
  WatchOptions watch;
  DownloadOptions download;
  // For View::Confirmation, e.g. "match 3 deleted".
  std::string confirmation;
  ExperimentOptions experiment;
  // `match start --wait`: follow the new match to its end, then summarise.
  bool wait = false;
};

}  // namespace hamr::cli
