#include "cli/app.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <ostream>
#include <vector>

#include "cli/api_error.hpp"
#include "cli/experiment_commands.hpp"
#include "cli/experiment_follow.hpp"
#include "cli/render/history_views.hpp"
#include "cli/render/match_views.hpp"
#include "cli/render/robot_views.hpp"
#include "cli/render/task_views.hpp"
#include "cli/render/team_views.hpp"
#include "cli/watch/replay_control.hpp"
#include "cli/watch/replay_history.hpp"
#include "cli/watch/replay_source.hpp"
#include "cli/watch/terminal_keys.hpp"
#include "cli/watch/watch_screen.hpp"

namespace hamr::cli {
namespace {

using nlohmann::json;

// ANSI: cursor home, clear to the end of the screen.
constexpr std::string_view kHome = "\x1b[H";
constexpr std::string_view kClearBelow = "\x1b[J";
// Erase from the cursor to the end of the line.
constexpr std::string_view kEraseToLineEnd = "\x1b[K";

tl::expected<std::string, std::string> read_token_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    return tl::make_unexpected(fmt::format("cannot read token file {}", path));
  }
  std::string token{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  while (!token.empty() && (token.back() == '\n' || token.back() == '\r' || token.back() == ' ')) {
    token.pop_back();
  }
  if (token.empty()) {
    return tl::make_unexpected(fmt::format("token file {} is empty", path));
  }
  return token;
}

bool is_loopback(const std::string& host) {
  return host == "localhost" || host == "[::1]" || host.rfind("127.", 0) == 0;
}

void print_raw(std::ostream& out, const std::string& body) {
  out << body;
  if (!body.empty() && body.back() != '\n') {
    out << '\n';
  }
}

}  // namespace

std::optional<std::string> process_environment(const std::string& name) {
  const char* value = std::getenv(name.c_str());
  if (value == nullptr || *value == '\0') {
    return std::nullopt;
  }
  return std::string(value);
}

App::App(Hooks hooks, std::ostream& out, std::ostream& err)
    : hooks_(std::move(hooks)), out_(out), err_(err) {}

ExitCode App::run(const std::vector<std::string>& args) {
  auto parsed = parse_command_line(args, hooks_.environment);
  if (!parsed) {
    (parsed.error().code == ExitCode::Ok ? out_ : err_) << parsed.error().text;
    return parsed.error().code;
  }
  Invocation& invocation = *parsed;
  auto& globals = invocation.globals;
  if (globals.token_file) {
    auto token = read_token_file(*globals.token_file);
    if (!token) {
      err_ << "error: " << token.error() << '\n';
      return ExitCode::Usage;
    }
    globals.token = *token;
  }
  const auto url = net::parse_url(globals.url);
  if (!url) {
    err_ << "error: " << url.error() << '\n';
    return ExitCode::Usage;
  }
  if (!globals.token && !globals.token_file && is_loopback(url->host)) {
    // A manager on this machine: its token file, if one is readable. Never
    // for another host, which must not see this machine's token.
    for (const auto& path : hooks_.local_token_files) {
      if (auto token = read_token_file(path)) {
        globals.token = *token;
        break;
      }
    }
  }
  if (auto loaded = load_plan_file(invocation); !loaded) {
    err_ << "error: " << loaded.error() << '\n';
    return ExitCode::Usage;
  }
  auto transport = hooks_.transport(*url, globals.token, globals.timeout);
  if (invocation.view == View::Download) {
    return download(invocation, *transport);
  }
  const auto response = transport->send(invocation.request);
  if (!response) {
    err_ << format_transport_error(response.error());
    return exit_code_for(response.error());
  }
  const ExitCode code = exit_code_for_status(response->status);
  if (code != ExitCode::Ok) {
    err_ << format_api_error(*response);
    return code;
  }
  if (invocation.view == View::Watch) {
    return watch(invocation, *transport, *response);
  }
  if (invocation.view == View::Experiment) {
    return show_experiment(invocation, *transport, *response,
                           {out_, err_, hooks_.clock, hooks_.out_is_terminal});
  }
  const ExitCode shown = show(invocation, *response);
  if (shown != ExitCode::Ok || !invocation.wait) {
    return shown;
  }
  return wait_for_end(invocation, *transport, json::parse(response->body, nullptr, false));
}

ExitCode App::wait_for_end(const Invocation& invocation, net::Transport& transport,
                           const json& match) {
  const auto id = match.value("id", 0L);
  const auto& server = match.contains("config") ? match["config"].value("server", json::object())
                                                : json::object();
  // Two halves of half_time seconds at 10 cycles a second.
  const int total = 2 * 10 * server.value("half_time", 300);
  // Only frames and status messages are read: no telemetry asked for.
  auto stream = transport.open_stream(fmt::format("/api/v1/stream?match={}&telemetry=", id));
  if (!stream) {
    err_ << format_transport_error(stream.error());
    return exit_code_for(stream.error());
  }
  const bool in_place = hooks_.out_is_terminal && !invocation.globals.json;
  std::string status = match.value("status", "starting");
  int cycle = 0;
  int left = 0;
  int right = 0;
  // The rate is measured from the first cycle seen moving.
  std::optional<std::pair<std::chrono::steady_clock::time_point, int>> first;
  std::optional<std::chrono::steady_clock::time_point> last_draw;
  int last_tenth = -1;
  const auto progress = [&](bool force) {
    if (invocation.globals.json) {
      return;
    }
    const auto now = hooks_.clock();
    if (!first && cycle > 0) {
      first = std::make_pair(now, cycle);
    }
    std::optional<long> eta;
    if (first && cycle > first->second && now > first->first) {
      const double seconds = std::chrono::duration<double>(now - first->first).count();
      const double rate = (cycle - first->second) / seconds;
      eta = static_cast<long>(std::max(0, total - cycle) / rate + 0.5);
    }
    const auto line = render::match_progress(match, cycle, total, left, right, eta);
    if (in_place) {
      if (force || !last_draw || now - *last_draw >= kRedrawInterval) {
        out_ << '\r' << line << kEraseToLineEnd;
        out_.flush();
        last_draw = now;
      }
      return;
    }
    // Not a terminal: a line for each tenth of the match.
    const int tenth = total > 0 ? std::min(10, cycle * 10 / total) : 0;
    if (force || tenth > last_tenth) {
      out_ << line << '\n';
      last_tenth = tenth;
    }
  };
  const auto final_status = [](const std::string& s) {
    return s == "finished" || s == "failed" || s == "aborted" || s == "stopped";
  };
  while (!final_status(status)) {
    auto message = (*stream)->next();
    if (!message) {
      if (in_place) {
        out_ << '\n';
      }
      err_ << format_transport_error(message.error());
      return ExitCode::Unreachable;
    }
    const auto parsed = json::parse(*message, nullptr, false);
    if (!parsed.is_object()) {
      continue;
    }
    const auto type = parsed.value("type", "");
    if (type != "frame" && type != "status") {
      continue;
    }
    cycle = parsed.value("cycle", cycle);
    if (parsed.contains("score") && parsed["score"].is_object()) {
      left = parsed["score"].value("left", left);
      right = parsed["score"].value("right", right);
    }
    if (type == "status") {
      status = parsed.value("status", status);
    }
    progress(final_status(status));
  }
  if (in_place) {
    out_ << '\n';
  }
  const auto summary = transport.send({"GET", fmt::format("/api/v1/matches/{}/summary", id), std::nullopt});
  if (!summary) {
    err_ << format_transport_error(summary.error());
    return exit_code_for(summary.error());
  }
  if (exit_code_for_status(summary->status) != ExitCode::Ok) {
    err_ << format_api_error(*summary);
    return exit_code_for_status(summary->status);
  }
  if (invocation.globals.json) {
    print_raw(out_, summary->body);
  } else {
    out_ << render::match_summary(json::parse(summary->body, nullptr, false));
  }
  return status == "finished" ? ExitCode::Ok : ExitCode::Other;
}

ExitCode App::download(const Invocation& invocation, net::Transport& transport) {
  const auto& download = invocation.download;
  const auto response = transport.download(invocation.request, download.path, download.gzip);
  if (!response) {
    err_ << format_transport_error(response.error());
    return exit_code_for(response.error());
  }
  const ExitCode code = exit_code_for_status(response->status);
  if (code != ExitCode::Ok) {
    err_ << format_api_error(*response);
    return code;
  }
  out_ << fmt::format("saved {} to {} ({} bytes{})\n", download.what, download.path,
                      response->saved, download.gzip ? ", gzip" : "");
  return ExitCode::Ok;
}

ExitCode App::show(const Invocation& invocation, const net::ApiResponse& response) {
  if (invocation.view == View::Confirmation) {
    out_ << invocation.confirmation << '\n';
    return ExitCode::Ok;
  }
  if (invocation.globals.json || invocation.view == View::Text) {
    print_raw(out_, response.body);
    return ExitCode::Ok;
  }
  const auto body = json::parse(response.body, nullptr, false);
  if (body.is_discarded()) {
    err_ << fmt::format("error: the manager's answer is not JSON (HTTP {}, {})\n", response.status,
                        response.content_type.empty() ? "no content type" : response.content_type);
    return ExitCode::Other;
  }
  switch (invocation.view) {
    case View::MatchCreated:
      out_ << render::match_created(body);
      break;
    case View::MatchList:
      out_ << render::match_list(body);
      break;
    case View::MatchDetails:
      out_ << render::match_details(body);
      break;
    case View::MatchStopping:
      out_ << render::match_stopping(body);
      break;
    case View::RobotList:
      out_ << render::robot_list(body);
      break;
    case View::RobotKilled:
      out_ << render::robot_action(body, "kill");
      break;
    case View::RobotRestarted:
      out_ << render::robot_action(body, "restart");
      break;
    case View::TaskCreated:
      out_ << render::task_created(body);
      break;
    case View::TaskList:
      out_ << render::task_list(body);
      break;
    case View::TaskDetails:
      out_ << render::task_details(body);
      break;
    case View::TaskCancelling:
      out_ << render::task_cancelling(body);
      break;
    case View::History:
      out_ << render::history(invocation.history_kind, body);
      break;
    case View::Summary:
      out_ << render::match_summary(body);
      break;
    case View::Health:
      out_ << render::health(body);
      break;
    case View::TeamList:
      out_ << render::team_list(body);
      break;
    case View::Text:
    case View::Watch:
    case View::Download:
    case View::Confirmation:
    case View::Experiment:
      break;
  }
  return ExitCode::Ok;
}

ExitCode App::watch(const Invocation& invocation, net::Transport& transport,
                    const net::ApiResponse& match) {
  const auto& options = invocation.watch;
  const auto match_json = json::parse(match.body, nullptr, false);
  if (!match_json.is_object()) {
    err_ << "error: the manager's match answer is not a JSON object\n";
    return ExitCode::Other;
  }
  watch::WatchScreen screen(options.match, match_json);
  const bool json_lines = invocation.globals.json;
  const bool in_place = !options.plain && hooks_.out_is_terminal;
  const bool color = in_place && !options.no_color;
  const auto draw = [&] {
    if (in_place) {
      // Each line clears what a longer line of the last redraw left.
      std::string text = screen.render(color);
      for (auto at = text.find('\n'); at != std::string::npos; at = text.find('\n', at + 4)) {
        text.insert(at, kEraseToLineEnd);
      }
      out_ << kHome << text << kEraseToLineEnd << kClearBelow;
    } else {
      out_ << screen.render(false) << '\n';
    }
    out_.flush();
  };
  if (screen.final()) {
    if (match_json.value("cycle", 0) > 0) {
      return replay(invocation, transport, screen, std::function<void()>(draw),
                    match_json.value("cycle", 0));
    }
    if (!json_lines) {
      draw();
    }
    return ExitCode::Ok;
  }

  auto stream = transport.open_stream(fmt::format("/api/v1/stream?match={}", options.match));
  if (!stream) {
    err_ << format_transport_error(stream.error());
    return exit_code_for(stream.error());
  }
  int frames = 0;
  std::optional<std::chrono::steady_clock::time_point> last_draw;
  for (;;) {
    auto message = (*stream)->next();
    if (!message) {
      if (!json_lines && screen.has_frame()) {
        draw();
      }
      err_ << format_transport_error(message.error());
      return ExitCode::Unreachable;
    }
    const auto parsed = json::parse(*message, nullptr, false);
    const auto update = screen.apply(parsed);
    if (json_lines && update != watch::WatchScreen::Update::Ignored) {
      print_raw(out_, *message);
      out_.flush();
    }
    if (update == watch::WatchScreen::Update::Frame) {
      ++frames;
    }
    const bool done = update == watch::WatchScreen::Update::Final ||
                      (options.frames > 0 && frames >= options.frames);
    if (done) {
      if (!json_lines) {
        draw();
      }
      return ExitCode::Ok;
    }
    if (json_lines || update == watch::WatchScreen::Update::Ignored || !screen.has_frame()) {
      continue;
    }
    const auto now = hooks_.clock();
    if (!last_draw || now - *last_draw >= kRedrawInterval) {
      draw();
      last_draw = now;
    }
  }
}

tl::expected<std::vector<int>, ExitCode> App::event_cycles(const std::string& kind, int match,
                                                           net::Transport& transport) {
  const std::string target =
      kind == "award" ? fmt::format("/api/v1/matches/{}/tasks?limit=1000", match)
                      : fmt::format("/api/v1/matches/{}/events?kind={}&limit=1000", match,
                                    kind == "goal" ? "goal" : "robot_killed");
  auto response = transport.send({"GET", target, std::nullopt});
  if (!response) {
    err_ << format_transport_error(response.error());
    return tl::make_unexpected(exit_code_for(response.error()));
  }
  if (response->status / 100 != 2) {
    err_ << format_api_error(*response);
    return tl::make_unexpected(exit_code_for_status(response->status));
  }
  const auto body = json::parse(response->body, nullptr, false);
  const char* key = kind == "award" ? "awarded_cycle" : "cycle";
  std::vector<int> cycles;
  for (const auto& item : body.is_object() ? body.value("items", json::array()) : json::array()) {
    if (item.contains(key) && item[key].is_number_integer()) {
      cycles.push_back(item[key].get<int>());
    }
  }
  std::sort(cycles.begin(), cycles.end());
  return cycles;
}

tl::expected<int, ExitCode> App::event_cycle(const Invocation& invocation,
                                             net::Transport& transport) {
  const auto& options = invocation.watch;
  const auto colon = options.from_event.find(':');
  const std::string kind = options.from_event.substr(0, colon);
  const int nth = colon == std::string::npos ? 1 : std::stoi(options.from_event.substr(colon + 1));
  auto cycles = event_cycles(kind, options.match, transport);
  if (!cycles) {
    return tl::make_unexpected(cycles.error());
  }
  if (cycles->size() < static_cast<std::size_t>(nth)) {
    err_ << fmt::format("error: match {} has {} {}{}: there is no {} {}\n", options.match,
                        cycles->size(), kind, cycles->size() == 1 ? "" : "s", kind, nth);
    return tl::make_unexpected(ExitCode::NotFound);
  }
  return (*cycles)[static_cast<std::size_t>(nth - 1)];
}

ExitCode App::replay(const Invocation& invocation, net::Transport& transport,
                     watch::WatchScreen& screen, const std::function<void()>& draw,
                     int last_cycle) {
  const auto& options = invocation.watch;
  const bool json_lines = invocation.globals.json;
  int from = options.from;
  if (!options.from_event.empty()) {
    auto cycle = event_cycle(invocation, transport);
    if (!cycle) {
      return cycle.error();
    }
    from = *cycle;
  }
  const auto fail = [this](const watch::ReplayError& error) {
    if (const auto* answer = std::get_if<net::ApiResponse>(&error)) {
      err_ << format_api_error(*answer);
      return exit_code_for_status(answer->status);
    }
    const auto& failure = std::get<net::TransportError>(error);
    err_ << format_transport_error(failure);
    return exit_code_for(failure);
  };
  // On a terminal, drawn in place: keys pause, speed up and seek.
  std::unique_ptr<watch::KeyReader> keys;
  std::optional<watch::ReplayControl> control;
  if (!json_lines && !options.plain && hooks_.out_is_terminal && hooks_.open_keys) {
    std::vector<int> events;
    for (const char* kind : {"goal", "kill", "award"}) {
      auto cycles = event_cycles(kind, options.match, transport);
      if (!cycles) {
        return cycles.error();
      }
      events.insert(events.end(), cycles->begin(), cycles->end());
    }
    keys = hooks_.open_keys();
    if (keys) {
      control.emplace(options.speed, std::move(events), last_cycle);
    }
  }
  const watch::WatchScreen initial = screen;
  std::optional<watch::ReplaySource> source;
  // The coordination lines (not with --json, which prints the frames only).
  std::optional<watch::ReplayHistory> history;
  // Frame k is due (cycle_k - first cycle) / (10 * speed) seconds after the first.
  std::optional<std::chrono::steady_clock::time_point> start;
  int first_cycle = 0;
  int shown_cycle = from;
  const auto per_cycle = [&] {
    return std::chrono::duration_cast<std::chrono::steady_clock::duration>(
               std::chrono::milliseconds(100)) /
           (control ? control->speed() : options.speed);
  };
  const auto open_at = [&](int cycle) -> tl::expected<void, watch::ReplayError> {
    source.emplace(transport, options.match, cycle);
    screen = initial;
    start.reset();
    shown_cycle = cycle;
    if (json_lines) {
      return {};
    }
    history.emplace(transport, options.match, cycle);
    return history->load();
  };
  const auto redraw = [&] {
    if (control) {
      screen.set_footer(control->status_line());
    }
    draw();
  };
  // While paused or before a frame is due: the keys. Returns the command
  // that ends the wait (None: the frame is due).
  const auto wait_keys = [&](std::optional<std::chrono::steady_clock::time_point> due) {
    using Kind = watch::ReplayControl::Command::Kind;
    for (;;) {
      const auto now = hooks_.clock();
      if (control->playing() && due && now >= *due) {
        return watch::ReplayControl::Command{};
      }
      const auto key = keys->wait(control->playing() && due ? *due - now : kRedrawInterval);
      if (!key) {
        continue;
      }
      const auto command = control->key(*key, shown_cycle);
      if (command.kind == Kind::Changed) {
        // Paced from now at the new speed (or from the resume).
        start = hooks_.clock();
        first_cycle = shown_cycle;
        redraw();
        if (due && control->playing()) {
          return watch::ReplayControl::Command{Kind::Changed, 0};
        }
      } else if (command.kind != Kind::None) {
        return command;
      }
    }
  };
  if (auto opened = open_at(from); !opened) {
    return fail(opened.error());
  }
  std::optional<std::chrono::steady_clock::time_point> last_draw;
  int frames = 0;
  for (;;) {
    auto next = source->next();
    if (!next) {
      return fail(next.error());
    }
    if (!*next) {
      if (!control) {
        break;
      }
      // The end: paused on the last frame until a seek or quit.
      control->ended();
      redraw();
      const auto command = wait_keys(std::nullopt);
      if (command.kind == watch::ReplayControl::Command::Kind::Quit) {
        return ExitCode::Ok;
      }
      if (auto opened = open_at(command.cycle); !opened) {
        return fail(opened.error());
      }
      continue;
    }
    const auto& message = **next;
    const int cycle = message.value("cycle", 0);
    if (!start) {
      start = hooks_.clock();
      first_cycle = cycle;
    } else {
      const auto due = *start + per_cycle() * (cycle - first_cycle);
      if (control) {
        auto command = wait_keys(due);
        while (command.kind == watch::ReplayControl::Command::Kind::Changed) {
          command = wait_keys(*start + per_cycle() * (cycle - first_cycle));
        }
        if (command.kind == watch::ReplayControl::Command::Kind::Quit) {
          return ExitCode::Ok;
        }
        if (command.kind == watch::ReplayControl::Command::Kind::Seek) {
          if (auto opened = open_at(command.cycle); !opened) {
            return fail(opened.error());
          }
          continue;
        }
      } else if (const auto wait = due - hooks_.clock();
                 wait > std::chrono::steady_clock::duration::zero()) {
        hooks_.sleep(wait);
      }
    }
    if (history) {
      auto lines = history->until(cycle);
      if (!lines) {
        return fail(lines.error());
      }
      for (const auto& line : *lines) {
        (void)screen.apply(line);
      }
    }
    if (screen.apply(message) != watch::WatchScreen::Update::Frame) {
      continue;
    }
    shown_cycle = cycle;
    ++frames;
    if (json_lines) {
      print_raw(out_, message.dump());
      out_.flush();
    } else if (const auto now = hooks_.clock(); !last_draw || now - *last_draw >= kRedrawInterval) {
      redraw();
      last_draw = now;
    }
    if (options.frames > 0 && frames >= options.frames) {
      break;
    }
  }
  if (!json_lines) {
    redraw();
  }
  return ExitCode::Ok;
}

}  // namespace hamr::cli
