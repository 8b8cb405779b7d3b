#include "cli/command_line.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <charconv>
#include <limits>
#include <nlohmann/json.hpp>
#include <regex>
#include <type_traits>

#include "agent/architecture_names.hpp"
#include "cli/experiment_commands.hpp"
#include "cli/net/url.hpp"
#include "cli/render/history_views.hpp"

namespace hamr::cli {
namespace {

using nlohmann::json;

constexpr const char* kApi = "/api/v1";

// "?a=1&b=x" from the options that were given, in the order added.
class Query {
 public:
  void add(const std::string& key, const std::string& value) {
    text_ += text_.empty() ? '?' : '&';
    text_ += net::percent_encode(key) + '=' + net::percent_encode(value);
  }
  template <class T>
  void add_if(const CLI::Option* option, const std::string& key, const T& value) {
    if (option->count() > 0) {
      if constexpr (std::is_same_v<T, std::string>) {
        add(key, value);
      } else {
        add(key, std::to_string(value));
      }
    }
  }
  [[nodiscard]] const std::string& text() const { return text_; }

 private:
  std::string text_;
};

const CLI::Validator kRobotId(
    [](std::string& value) -> std::string {
      const auto dash = value.find('-');
      const std::string side = value.substr(0, dash);
      const std::string number = dash == std::string::npos ? "" : value.substr(dash + 1);
      const bool side_ok = side == "left" || side == "right";
      const bool number_ok = !number.empty() && number.size() <= 2 &&
                             std::all_of(number.begin(), number.end(), ::isdigit) &&
                             std::stoi(number) >= 1 && std::stoi(number) <= 11 && number[0] != '0';
      if (!side_ok || !number_ok) {
        return "a robot is left-N or right-N with N in 1..11";
      }
      return {};
    },
    "ROBOT", "robot id");

// An integer option in low..high, refused in the option's own units
// ("--half-time: 0 is not in 1..3600 seconds"), not CLI11's generic range.
CLI::Validator integer_in(long long low, long long high, const std::string& unit) {
  const std::string range =
      high == std::numeric_limits<int>::max() ? fmt::format("{} or more", low)
                                              : fmt::format("{}..{}", low, high);
  return CLI::Validator(
      [low, high, range, unit](std::string& value) -> std::string {
        long long number = 0;
        const auto [end, ec] =
            std::from_chars(value.data(), value.data() + value.size(), number);
        if (value.empty() || ec != std::errc() || end != value.data() + value.size() ||
            number < low || number > high) {
          return fmt::format("{} is not {}{}{}", value, range, unit.empty() ? "" : " ", unit);
        }
        return {};
      },
      unit.empty() ? range : range + " " + unit);
}

const CLI::Validator kMatchIdCheck = integer_in(1, std::numeric_limits<int>::max(), "");

// agent/architecture_names.hpp's list.
const std::vector<std::string> kArchitectures = [] {
  std::vector<std::string> names;
  for (const auto& architecture : architectures::kArchitectures) {
    names.emplace_back(architecture.name);
  }
  return names;
}();
// What `match list --architecture` may ask for: the architectures, and the
// API's name for an external team's side (docs/opponents.md).
const std::vector<std::string> kListedStacks = [] {
  auto names = kArchitectures;
  names.emplace_back("command");
  return names;
}();
const std::vector<std::string> kStatuses = {"starting", "running", "finished",
                                            "failed",   "aborted", "stopped"};
const std::vector<std::string> kTaskStatuses = {"queued",    "bidding", "awarded", "underway",
                                                "completed", "failed",  "expired", "cancelled"};
const std::vector<std::string> kTaskKinds = {"mark",        "guard",   "goto",      "intercept",
                                             "defend_goal", "pass_to", "formation", "play"};
const std::vector<std::string> kSides = {"left", "right"};
const std::vector<std::string> kDirections = {"sent", "heard", "blocked"};

std::string match_path(int id) { return fmt::format("{}/matches/{}", kApi, id); }

std::string robot_path(int match, const std::string& robot) {
  return fmt::format("{}/robots/{}", match_path(match), net::percent_encode(robot));
}

// Storage for every option; CLI11 writes into it while parsing.
struct Values {
  // match start
  std::string left_name, right_name, left_arch, right_arch, left_formation, right_formation;
  // --left/--right: named teams of the manager's teams file.
  std::string left_team, right_team;
  std::vector<std::string> left_comm, right_comm, server_options;
  int players = 0, left_players = 0, right_players = 0, half_time = 0;
  long long seed = 0;
  bool realtime = false;
  std::string rcssserver, external;
  // lists and filters
  std::string status, team, architecture, side, robot, kind, direction;
  int limit = 0, offset = 0, from = 0, to = 0, tail = 0;
  bool csv = false;
  // ids
  int match = 0, task = 0;
  std::string robot_id, history_kind;
  // task inject
  int unum = 0, priority = 0, deadline = 0, robots_needed = 0;
  double x = 0, y = 0, radius = 0;
  std::string name, target_robot;
  // downloads
  std::string output, what;
  bool rcl = false;
  // watch
  int frames = 0, speed = 1, from_cycle = 0;
  std::string from_event;
  bool plain = false, no_color = false;
  double timeout_s = 10;
};

tl::expected<json, std::string> parse_server_options(const std::vector<std::string>& options) {
  json out = json::object();
  for (const auto& option : options) {
    const auto eq = option.find('=');
    if (eq == std::string::npos || eq == 0) {
      return tl::make_unexpected(
          fmt::format("--option {}: must be NAME=VALUE (e.g. server::goal_width=14.02)", option));
    }
    out[option.substr(0, eq)] = option.substr(eq + 1);
  }
  return out;
}

tl::expected<std::pair<std::string, int>, std::string> parse_host_port(const std::string& text) {
  const auto colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0) {
    return tl::make_unexpected(fmt::format("--external {}: must be HOST:PORT", text));
  }
  const std::string port = text.substr(colon + 1);
  if (port.empty() || port.size() > 5 || !std::all_of(port.begin(), port.end(), ::isdigit) ||
      std::stoi(port) < 1 || std::stoi(port) > 65535) {
    return tl::make_unexpected(fmt::format("--external {}: port must be in 1..65535", text));
  }
  return std::make_pair(text.substr(0, colon), std::stoi(port));
}

}  // namespace

tl::expected<Invocation, ParseStop> parse_command_line(const std::vector<std::string>& args,
                                                       const Environment& environment) {
  Invocation invocation;
  Values v;
  auto& globals = invocation.globals;
  if (auto url = environment("HAMR_URL")) {
    globals.url = *url;
  }

  CLI::App app{"hamrctl: the terminal client of hamr-manager (REST API and live match view)",
               "hamrctl"};
  app.footer(std::string(exit_code_help()));
  app.require_subcommand(1);
  app.fallthrough();
  std::string token;
  std::string token_file;
  app.add_option("--url", globals.url, "Manager URL (env HAMR_URL)")->capture_default_str();
  auto* token_option =
      app.add_option("--token", token, "Bearer token (else env HAMR_TOKEN, else --token-file)");
  auto* token_file_option =
      app.add_option("--token-file", token_file, "File holding the bearer token");
  app.add_flag("--json", globals.json, "Print the API's JSON as it is, for scripts");
  app.add_option("--timeout", v.timeout_s, "Seconds to wait for the manager per step")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();

  // A subcommand of `parent` whose first positional is MATCH.
  const auto add_match_command = [&v](CLI::App* parent, const std::string& command_name,
                                      const std::string& description) {
    auto* command = parent->add_subcommand(command_name, description);
    command->add_option("match", v.match, "Match id")->required()->check(kMatchIdCheck);
    return command;
  };
  const auto add_paging = [&v](CLI::App* command) {
    return std::make_pair(
        command->add_option("--limit", v.limit, "Rows per page (1-1000, default 100)")
            ->check(CLI::Range(1, 1000)),
        command->add_option("--offset", v.offset, "Rows to skip")->check(CLI::NonNegativeNumber));
  };

  // match ...
  auto* match = app.add_subcommand("match", "Start, list, show and stop matches");
  match->require_subcommand(1);
  auto* match_start = match->add_subcommand("start", "Start a match; prints the new match id");
  match_start->add_option("--left", v.left_team,
                          "Left team: a name of the manager's teams file (hamrctl team list)");
  match_start->add_option("--right", v.right_team,
                          "Right team: a name of the manager's teams file, e.g. helios");
  match_start->add_option("--left-name", v.left_name, "Left team name (1-15 of [A-Za-z0-9_-])");
  match_start->add_option("--left-arch", v.left_arch, "Left architecture")
      ->check(CLI::IsMember(kArchitectures));
  match_start->add_option("--right-name", v.right_name, "Right team name");
  match_start->add_option("--right-arch", v.right_arch, "Right architecture")
      ->check(CLI::IsMember(kArchitectures));
  auto* players = match_start->add_option("--players", v.players, "Robots per team (1-11)")
                      ->check(CLI::Range(1, 11));
  auto* left_players =
      match_start->add_option("--left-players", v.left_players, "Left robots (1-11)")
          ->check(CLI::Range(1, 11));
  auto* right_players =
      match_start->add_option("--right-players", v.right_players, "Right robots (1-11)")
          ->check(CLI::Range(1, 11));
  match_start->add_option("--left-formation", v.left_formation, "Left formation, e.g. 4-4-2");
  match_start->add_option("--right-formation", v.right_formation, "Right formation");
  match_start->add_option(
      "--left-comm", v.left_comm,
      "Left layers allowed to talk (controller sequencer deliberator coordinator)");
  match_start->add_option("--right-comm", v.right_comm, "Right layers allowed to talk");
  auto* seed = match_start->add_option("--seed", v.seed, "Simulator seed (default: chosen)")
                   ->check(CLI::NonNegativeNumber);
  auto* half_time =
      match_start->add_option("--half-time", v.half_time, "Half time in seconds (10 cycles/s)")
          ->check(integer_in(1, 3600, "seconds"));
  match_start->add_flag("--realtime", v.realtime, "Real-time simulator instead of synchronous");
  match_start->add_flag("--wait", invocation.wait,
                        "Follow the match to its end (progress: cycle, score, ETA), then print "
                        "its summary");
  auto* rcssserver = match_start->add_option("--rcssserver", v.rcssserver,
                                             "Run this rcssserver binary instead of hamr-sim");
  auto* external = match_start->add_option("--external", v.external,
                                           "Use an already running server at HOST:PORT");
  rcssserver->excludes(external);
  match_start->add_option("--option", v.server_options, "Server option NAME=VALUE (repeatable)")
      ->allow_extra_args(false);

  auto* match_list = match->add_subcommand("list", "List matches, newest first");
  auto* status = match_list->add_option("--status", v.status, "Only matches in this status")
                     ->check(CLI::IsMember(kStatuses));
  auto* team = match_list->add_option("--team", v.team, "Only matches this team played");
  auto* architecture =
      match_list
          ->add_option("--architecture", v.architecture,
                        "Only matches with this architecture (command: an external team)")
          ->check(CLI::IsMember(kListedStacks));
  const auto match_paging = add_paging(match_list);
  auto* match_show = add_match_command(match, "show", "Show one match");
  auto* match_stop = add_match_command(match, "stop", "Stop a match (its processes are ended)");
  auto* match_delete = add_match_command(
      match, "delete", "Delete a match that is over: its history and its files");
  auto* match_log = add_match_command(
      match, "log", "Save a match's game log (RCG, for rcssmonitor or soccerwindow2) to a file");
  auto* log_output = match_log->add_option(
      "-o,--output", v.output, "File to write (default match-M.rcg; a name ending in .gz is "
                               "stored gzip-compressed)");
  match_log->add_flag("--rcl", v.rcl, "The RCL text log (messages, commands) instead");

  // robot ...
  auto* robot = app.add_subcommand("robot", "List, kill and restart robots; read their logs");
  robot->require_subcommand(1);
  auto* robot_list = add_match_command(robot, "list", "List a match's robots");
  // A subcommand of `parent` on one robot: MATCH ROBOT.
  const auto add_robot_command = [&](CLI::App* parent, const std::string& command_name,
                                     const std::string& description) {
    auto* command = add_match_command(parent, command_name, description);
    command->add_option("robot", v.robot_id, "Robot id, e.g. left-7")->required()->check(kRobotId);
    return command;
  };
  auto* robot_kill = add_robot_command(robot, "kill", "Kill a robot's process (SIGKILL)");
  auto* robot_restart = add_robot_command(robot, "restart", "Start a fresh process for a robot");
  auto* robot_log = add_robot_command(robot, "log", "Print the end of a robot's stderr log");
  auto* tail =
      robot_log->add_option("--tail", v.tail, "Lines (default 200)")
          ->check(integer_in(1, 10000, "lines"));

  // task ...
  auto* task = app.add_subcommand("task", "Inject, list, show and cancel tasks");
  task->require_subcommand(1);
  auto* task_inject = add_match_command(task, "inject", "Hand a task to a team's live robots");
  auto* inject_side = task_inject->add_option("--side", v.side, "Team side (else the --robot's)")
                          ->check(CLI::IsMember(kSides));
  task_inject->add_option("--kind", v.kind, "Task kind")
      ->required()
      ->check(CLI::IsMember(kTaskKinds));
  auto* unum =
      task_inject->add_option("--unum", v.unum, "Opponent (mark) or team-mate (pass_to), 1-11")
          ->check(CLI::Range(1, 11));
  auto* x = task_inject->add_option("--x", v.x, "Point x in metres (goto, guard)");
  auto* y = task_inject->add_option("--y", v.y, "Point y in metres (goto, guard)");
  auto* radius = task_inject->add_option("--radius", v.radius, "Guard radius in metres")
                     ->check(CLI::PositiveNumber);
  auto* name = task_inject->add_option("--name", v.name, "Formation or play name");
  auto* priority = task_inject->add_option("--priority", v.priority, "Priority (higher first)");
  auto* deadline = task_inject->add_option("--deadline", v.deadline, "Deadline in cycles (0: none)")
                       ->check(CLI::NonNegativeNumber);
  auto* robots_needed = task_inject->add_option("--robots-needed", v.robots_needed, "Robots (1-11)")
                            ->check(CLI::Range(1, 11));
  auto* target_robot =
      task_inject
          ->add_option("--robot", v.target_robot, "Hand it to this robot only (it spreads it)")
          ->check(kRobotId);
  auto* task_list = add_match_command(task, "list", "List a match's tasks");
  auto* task_side =
      task_list->add_option("--side", v.side, "Only this side")->check(CLI::IsMember(kSides));
  auto* task_status = task_list->add_option("--status", v.status, "Only tasks in this status")
                          ->check(CLI::IsMember(kTaskStatuses));
  // A subcommand of `parent` on one task: MATCH TASK.
  const auto add_task_command = [&](CLI::App* parent, const std::string& command_name,
                                    const std::string& description) {
    auto* command = add_match_command(parent, command_name, description);
    command->add_option("task", v.task, "Task id")->required()->check(integer_in(1, 99, ""));
    return command;
  };
  auto* task_show = add_task_command(task, "show", "Show a task and its state changes");
  auto* task_cancel = add_task_command(task, "cancel", "Cancel a task");

  // history, summary, health, watch
  // `history M KIND` reads a page; `history export M --what KIND` saves a
  // whole list: the positionals are checked below, when no export is asked.
  auto* history = app.add_subcommand(
      "history", "A match's recorded events, utilities, bids, awards or messages");
  auto* history_match =
      history->add_option("match", v.match, "Match id")->check(kMatchIdCheck);
  auto* history_kind_name = history->add_option(
      "kind", v.history_kind, "events, utilities, bids, awards or messages")
      ->check(CLI::IsMember(std::vector<std::string>(std::begin(render::kHistoryKinds),
                                                     std::end(render::kHistoryKinds))));
  auto* history_robot = history->add_option("--robot", v.robot, "Only this robot")->check(kRobotId);
  auto* from = history->add_option("--from", v.from, "From this cycle (inclusive)")
                   ->check(CLI::NonNegativeNumber);
  auto* to =
      history->add_option("--to", v.to, "To this cycle (inclusive)")->check(CLI::NonNegativeNumber);
  auto* history_kind =
      history->add_option("--kind", v.kind, "Only this kind (event or message kind)");
  auto* direction =
      history->add_option("--direction", v.direction, "Messages only: sent, heard or blocked")
          ->check(CLI::IsMember(kDirections));
  const auto history_paging = add_paging(history);
  history->add_flag("--csv", v.csv, "CSV with a header row instead of a table");
  auto* history_export = history->add_subcommand(
      "export", "Save a whole history list (every row, all pages) as CSV to a file");
  history_export->add_option("match", v.match, "Match id")->required()->check(kMatchIdCheck);
  history_export->add_option("--what", v.what, "events, utilities, bids, awards or messages")
      ->required()
      ->check(CLI::IsMember(std::vector<std::string>(std::begin(render::kHistoryKinds),
                                                     std::end(render::kHistoryKinds))));
  auto* export_robot =
      history_export->add_option("--robot", v.robot, "Only this robot")->check(kRobotId);
  auto* export_from = history_export->add_option("--from", v.from, "From this cycle (inclusive)")
                          ->check(CLI::NonNegativeNumber);
  auto* export_to = history_export->add_option("--to", v.to, "To this cycle (inclusive)")
                        ->check(CLI::NonNegativeNumber);
  auto* export_kind =
      history_export->add_option("--kind", v.kind, "Only this kind (event or message kind)");
  auto* export_direction =
      history_export
          ->add_option("--direction", v.direction, "Messages only: sent, heard or blocked")
          ->check(CLI::IsMember(kDirections));
  history_export->add_option("-o,--output", v.output, "File to write")->required();

  auto* summary = add_match_command(
      &app, "summary", "A match's score, messages, tasks, kills and auction agreement");
  auto* health = app.add_subcommand("health", "Is the manager up?");
  // team ...
  auto* team_command = app.add_subcommand("team", "The manager's named teams (--teams FILE)");
  team_command->require_subcommand(1);
  auto* team_list = team_command->add_subcommand(
      "list", "List the named teams a match may play (match start --right NAME)");
  auto* watch = add_match_command(&app, "watch", "Live view of a match: field, score, auction");
  watch->add_option("--frames", v.frames, "Stop after this many frames")
      ->check(integer_in(1, std::numeric_limits<int>::max(), "frames"));
  watch->add_flag("--plain", v.plain,
                  "No colours, no redrawing in place (also when not a terminal)");
  watch->add_flag("--no-color", v.no_color, "No colours");
  watch->add_option("--speed", v.speed,
                    "Replay speed of a match that is over, times 10 cycles a second (default 1)")
      ->check(integer_in(1, 100, "speed"));
  auto* from_cycle = watch->add_option("--from", v.from_cycle,
                                       "Replay of a match that is over: start at this cycle");
  from_cycle->check(integer_in(0, std::numeric_limits<int>::max(), "cycles"));
  watch
      ->add_option("--from-event", v.from_event,
                   "Replay of a match that is over: start at the Nth goal, kill or task award "
                   "(goal, kill:2, award:3)")
      ->check(CLI::Validator(
          [](std::string& value) -> std::string {
            static const std::regex kEvent("(goal|kill|award)(:[1-9][0-9]{0,5})?");
            return std::regex_match(value, kEvent)
                       ? std::string()
                       : value + " is not goal, kill or award with an optional :N";
          },
          "goal|kill|award[:N]"))
      ->excludes(from_cycle);

  const ExperimentCommands experiments(app);

  std::vector<std::string> reversed(args.rbegin(), args.rend());
  try {
    app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    return tl::make_unexpected(ParseStop{ExitCode::Ok, app.help()});
  } catch (const CLI::CallForAllHelp&) {
    return tl::make_unexpected(ParseStop{ExitCode::Ok, app.help("", CLI::AppFormatMode::All)});
  } catch (const CLI::ParseError& error) {
    return tl::make_unexpected(ParseStop{
        ExitCode::Usage, fmt::format("error: {}\nRun with --help for more.\n", error.what())});
  }
  const auto usage = [](std::string message) {
    return tl::make_unexpected(ParseStop{ExitCode::Usage, "error: " + message + "\n"});
  };

  globals.timeout = std::chrono::milliseconds(static_cast<long long>(v.timeout_s * 1000.0));
  if (token_option->count() > 0) {
    globals.token = token;
  } else if (auto env_token = environment("HAMR_TOKEN")) {
    globals.token = *env_token;
  } else if (token_file_option->count() > 0) {
    globals.token_file = token_file;
  }
  if (auto url = net::parse_url(globals.url); !url) {
    return usage(url.error());
  }

  auto& request = invocation.request;
  request.method = "GET";
  if (match_start->parsed()) {
    json body = json::object();
    json server = json::object();
    if (rcssserver->count() > 0) {
      server["kind"] = "rcssserver";
      server["binary"] = v.rcssserver;
    } else if (external->count() > 0) {
      auto host_port = parse_host_port(v.external);
      if (!host_port) {
        return usage(host_port.error());
      }
      server["kind"] = "external";
      server["host"] = host_port->first;
      server["port"] = host_port->second;
    }
    if (v.realtime) {
      server["synch_mode"] = false;
    }
    if (half_time->count() > 0) {
      server["half_time"] = v.half_time;
    }
    if (seed->count() > 0) {
      server["seed"] = v.seed;
    }
    if (!v.server_options.empty()) {
      auto options = parse_server_options(v.server_options);
      if (!options) {
        return usage(options.error());
      }
      server["options"] = *options;
    }
    // A side's body; a named team takes only a name and players besides.
    const auto side = [&](const std::string& named, const std::string& team_name,
                          const std::string& arch, const CLI::Option* side_players,
                          int side_count, const std::string& formation,
                          const std::vector<std::string>& comm) -> tl::expected<json, std::string> {
      json out = json::object();
      if (!named.empty()) {
        if (!arch.empty() || !formation.empty() || !comm.empty()) {
          return tl::make_unexpected(fmt::format(
              "{} is a team of the manager's teams file: its architecture, formation and "
              "talking layers are the file's",
              named));
        }
        out["team"] = named;
      }
      if (!team_name.empty()) {
        out["name"] = team_name;
      }
      if (!arch.empty()) {
        out["architecture"] = arch;
      }
      if (side_players->count() > 0) {
        out["players"] = side_count;
      } else if (players->count() > 0) {
        out["players"] = v.players;
      }
      json options = json::object();
      if (!formation.empty()) {
        options["formation"] = formation;
      }
      if (!comm.empty()) {
        options["comm_layers"] = comm;
      }
      if (!options.empty()) {
        out["options"] = options;
      }
      return out;
    };
    if (!server.empty()) {
      body["server"] = server;
    }
    const auto left = side(v.left_team, v.left_name, v.left_arch, left_players, v.left_players,
                           v.left_formation, v.left_comm);
    const auto right = side(v.right_team, v.right_name, v.right_arch, right_players,
                            v.right_players, v.right_formation, v.right_comm);
    if (!left || !right) {
      return usage(!left ? left.error() : right.error());
    }
    if (!left->empty()) {
      body["left"] = *left;
    }
    if (!right->empty()) {
      body["right"] = *right;
    }
    request = {"POST", fmt::format("{}/matches", kApi), body.dump()};
    invocation.view = View::MatchCreated;
  } else if (match_list->parsed()) {
    Query query;
    query.add_if(status, "status", v.status);
    query.add_if(team, "team", v.team);
    query.add_if(architecture, "architecture", v.architecture);
    query.add_if(match_paging.first, "limit", v.limit);
    query.add_if(match_paging.second, "offset", v.offset);
    request.target = fmt::format("{}/matches{}", kApi, query.text());
    invocation.view = View::MatchList;
  } else if (match_show->parsed()) {
    request.target = match_path(v.match);
    invocation.view = View::MatchDetails;
  } else if (match_stop->parsed()) {
    request = {"POST", match_path(v.match) + "/stop", std::nullopt};
    invocation.view = View::MatchStopping;
  } else if (robot_list->parsed()) {
    request.target = match_path(v.match) + "/robots";
    invocation.view = View::RobotList;
  } else if (robot_kill->parsed()) {
    request = {"POST", robot_path(v.match, v.robot_id) + "/kill", std::nullopt};
    invocation.view = View::RobotKilled;
  } else if (robot_restart->parsed()) {
    request = {"POST", robot_path(v.match, v.robot_id) + "/restart", std::nullopt};
    invocation.view = View::RobotRestarted;
  } else if (robot_log->parsed()) {
    Query query;
    query.add_if(tail, "tail", v.tail);
    request.target = robot_path(v.match, v.robot_id) + "/log" + query.text();
    invocation.view = View::Text;
  } else if (task_inject->parsed()) {
    json params = json::object();
    const std::string& kind = v.kind;
    if (kind == "mark" || kind == "pass_to") {
      if (unum->count() == 0) {
        return usage(fmt::format("task kind {} needs --unum", kind));
      }
      params["unum"] = v.unum;
    } else if (kind == "goto" || kind == "guard") {
      if (x->count() == 0 || y->count() == 0) {
        return usage(fmt::format("task kind {} needs --x and --y", kind));
      }
      params["x"] = v.x;
      params["y"] = v.y;
      if (kind == "guard") {
        if (radius->count() == 0) {
          return usage("task kind guard needs --radius");
        }
        params["radius"] = v.radius;
      }
    } else if (kind == "formation" || kind == "play") {
      if (name->count() == 0) {
        return usage(fmt::format("task kind {} needs --name", kind));
      }
      params["name"] = v.name;
    }
    const bool stray = (unum->count() > 0 && params.find("unum") == params.end()) ||
                       (x->count() + y->count() > 0 && params.find("x") == params.end()) ||
                       (radius->count() > 0 && params.find("radius") == params.end()) ||
                       (name->count() > 0 && params.find("name") == params.end());
    if (stray) {
      return usage(fmt::format("a parameter given does not belong to task kind {}", kind));
    }
    if (inject_side->count() == 0 && target_robot->count() == 0) {
      return usage("task inject needs --side, or --robot (whose side it takes)");
    }
    // The API takes the side from the robot when none is given.
    json body = {{"kind", kind}, {"params", params}};
    if (inject_side->count() > 0) {
      body["side"] = v.side;
    }
    if (priority->count() > 0) {
      body["priority"] = v.priority;
    }
    if (deadline->count() > 0) {
      body["deadline_cycles"] = v.deadline;
    }
    if (robots_needed->count() > 0) {
      body["robots_needed"] = v.robots_needed;
    }
    if (target_robot->count() > 0) {
      if (inject_side->count() > 0 && v.target_robot.rfind(v.side + "-", 0) != 0) {
        return usage(fmt::format("--robot {} is not on side {}", v.target_robot, v.side));
      }
      body["robot"] = v.target_robot;
    }
    request = {"POST", match_path(v.match) + "/tasks", body.dump()};
    invocation.view = View::TaskCreated;
  } else if (task_list->parsed()) {
    Query query;
    query.add_if(task_side, "side", v.side);
    query.add_if(task_status, "status", v.status);
    request.target = match_path(v.match) + "/tasks" + query.text();
    invocation.view = View::TaskList;
  } else if (task_show->parsed()) {
    request.target = fmt::format("{}/tasks/{}", match_path(v.match), v.task);
    invocation.view = View::TaskDetails;
  } else if (task_cancel->parsed()) {
    request = {"DELETE", fmt::format("{}/tasks/{}", match_path(v.match), v.task), std::nullopt};
    invocation.view = View::TaskCancelling;
  } else if (match_delete->parsed()) {
    request = {"DELETE", match_path(v.match), std::nullopt};
    invocation.view = View::Confirmation;
    invocation.confirmation = fmt::format("match {} deleted", v.match);
  } else if (match_log->parsed()) {
    const char* extension = v.rcl ? "rcl" : "rcg";
    request.target = fmt::format("{}/log.{}", match_path(v.match), extension);
    invocation.view = View::Download;
    auto& download = invocation.download;
    download.path = log_output->count() > 0 ? v.output : fmt::format("match-{}.{}", v.match, extension);
    download.gzip = download.path.size() > 3 && download.path.ends_with(".gz");
    download.what = fmt::format("match {}'s log.{}", v.match, extension);
  } else if (history_export->parsed()) {
    if (export_from->count() > 0 && export_to->count() > 0 && v.from > v.to) {
      return usage(fmt::format("--from {} is after --to {}", v.from, v.to));
    }
    if (export_direction->count() > 0 && v.what != "messages") {
      return usage("--direction is for messages only");
    }
    Query query;
    query.add("format", "csv");
    query.add_if(export_robot, "robot", v.robot);
    query.add_if(export_from, "from", v.from);
    query.add_if(export_to, "to", v.to);
    query.add_if(export_kind, "kind", v.kind);
    query.add_if(export_direction, "direction", v.direction);
    request.target = fmt::format("{}/{}{}", match_path(v.match), v.what, query.text());
    invocation.view = View::Download;
    invocation.download = {v.output, false, fmt::format("match {}'s {}", v.match, v.what)};
  } else if (history->parsed()) {
    if (history_match->count() == 0 || history_kind_name->count() == 0) {
      return usage("history needs MATCH and KIND (events, utilities, bids, awards or messages), "
                   "or: history export MATCH --what KIND -o FILE");
    }
    if (from->count() > 0 && to->count() > 0 && v.from > v.to) {
      return usage(fmt::format("--from {} is after --to {}", v.from, v.to));
    }
    if (direction->count() > 0 && v.history_kind != "messages") {
      return usage("--direction is for history messages only");
    }
    Query query;
    query.add_if(history_robot, "robot", v.robot);
    query.add_if(from, "from", v.from);
    query.add_if(to, "to", v.to);
    query.add_if(history_kind, "kind", v.kind);
    query.add_if(direction, "direction", v.direction);
    query.add_if(history_paging.first, "limit", v.limit);
    query.add_if(history_paging.second, "offset", v.offset);
    if (v.csv) {
      query.add("format", "csv");
    }
    request.target = fmt::format("{}/{}{}", match_path(v.match), v.history_kind, query.text());
    invocation.view = v.csv ? View::Text : View::History;
    invocation.history_kind = v.history_kind;
  } else if (summary->parsed()) {
    request.target = match_path(v.match) + "/summary";
    invocation.view = View::Summary;
  } else if (health->parsed()) {
    request.target = fmt::format("{}/health", kApi);
    invocation.view = View::Health;
  } else if (team_list->parsed()) {
    request.target = fmt::format("{}/teams", kApi);
    invocation.view = View::TeamList;
  } else if (watch->parsed()) {
    request.target = match_path(v.match);
    invocation.view = View::Watch;
    invocation.watch = {v.match, v.frames, v.plain, v.no_color, v.speed, v.from_cycle, v.from_event};
  } else if (experiments.parsed()) {
    if (auto filled = experiments.fill(invocation); !filled) {
      return usage(filled.error());
    }
  } else {
    return usage("no command given; run with --help");
  }
  return invocation;
}

}  // namespace hamr::cli
