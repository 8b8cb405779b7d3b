#include "cli/experiment_follow.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>

#include "cli/api_error.hpp"
#include "cli/render/experiment_views.hpp"

namespace hamr::cli {
namespace {

using json = nlohmann::json;

// Erases the rest of the terminal line after a redraw.
constexpr const char* kClearToEol = "\x1b[K";

void print_body(std::ostream& out, const std::string& body) {
  out << body;
  if (!body.empty() && body.back() != '\n') {
    out << '\n';
  }
}

long games_over(const json& progress) {
  long over = 0;
  for (const char* key : {"finished", "failed", "stopped"}) {
    if (progress.contains(key) && progress[key].is_number_integer()) {
      over += progress[key].get<long>();
    }
  }
  return over;
}

// One call whose 2xx answer must be a JSON object; else the error is
// printed and its exit status returned.
tl::expected<json, ExitCode> get_json(net::Transport& transport, const std::string& target,
                                      std::ostream& err) {
  const auto response = transport.send({"GET", target, std::nullopt});
  if (!response) {
    err << format_transport_error(response.error());
    return tl::make_unexpected(exit_code_for(response.error()));
  }
  if (const ExitCode code = exit_code_for_status(response->status); code != ExitCode::Ok) {
    err << format_api_error(*response);
    return tl::make_unexpected(code);
  }
  auto body = json::parse(response->body, nullptr, false);
  if (!body.is_object()) {
    err << fmt::format("error: the manager's answer to {} is not a JSON object\n", target);
    return tl::make_unexpected(ExitCode::Other);
  }
  return body;
}

// The --wait loop of `experiment run`: the stream first, then the
// experiment's current state (so no message between the two is missed),
// then every message of this experiment until it is no longer running.
ExitCode follow(std::int64_t id, bool json_lines, net::Transport& transport,
                const ExperimentConsole& console) {
  auto stream = transport.open_stream("/api/v1/stream");
  if (!stream) {
    console.err << format_transport_error(stream.error());
    return exit_code_for(stream.error());
  }
  const std::string target = fmt::format("/api/v1/experiments/{}", id);
  auto current = get_json(transport, target, console.err);
  if (!current) {
    return current.error();
  }
  std::string status = current->value("status", "");
  json progress = current->value("progress", json::object());
  const auto started = console.clock();
  const long over_at_start = games_over(progress);
  std::string last_line;
  // Draws the progress line when it changed (a game's end and the
  // experiment's end carry the same counts).
  const auto draw = [&] {
    if (json_lines) {
      return;
    }
    std::optional<long> eta;
    const long done_since = games_over(progress) - over_at_start;
    if (done_since > 0) {
      const auto elapsed =
          std::chrono::duration_cast<std::chrono::seconds>(console.clock() - started).count();
      const long left = progress.value("games", 0L) - games_over(progress);
      eta = static_cast<long>(static_cast<double>(elapsed) / static_cast<double>(done_since) *
                              static_cast<double>(left));
    }
    const std::string line =
        fmt::format("experiment {}: {}", id, render::progress_line(progress, eta));
    if (line == last_line) {
      return;
    }
    last_line = line;
    if (console.terminal) {
      console.out << '\r' << line << kClearToEol;
    } else {
      console.out << line << '\n';
    }
    console.out.flush();
  };
  draw();
  while (status == "running") {
    auto message = (*stream)->next();
    if (!message) {
      if (console.terminal && !json_lines) {
        console.out << '\n';
      }
      console.err << format_transport_error(message.error());
      return ExitCode::Unreachable;
    }
    const auto parsed = json::parse(*message, nullptr, false);
    if (!parsed.is_object() || parsed.value("type", "") != "experiment" ||
        parsed.value("experiment", std::int64_t{0}) != id) {
      continue;
    }
    if (json_lines) {
      print_body(console.out, *message);
    }
    status = parsed.value("status", status);
    if (parsed.contains("progress") && parsed["progress"].is_object()) {
      progress = parsed["progress"];
    }
    draw();
  }
  if (console.terminal && !json_lines) {
    console.out << '\n';
  }
  auto report = get_json(transport, target + "/report", console.err);
  if (!report) {
    return report.error();
  }
  if (json_lines) {
    console.out << report->dump() << '\n';
  } else {
    console.out << '\n' << render::experiment_report(*report);
  }
  if (status == "failed") {
    const auto& experiment = (*report)["experiment"];
    const auto error = experiment.contains("error") && experiment["error"].is_string()
                           ? experiment["error"].get<std::string>()
                           : std::string("no reason given");
    console.err << fmt::format("error: experiment {} failed: {}\n", id, error);
    return ExitCode::Other;
  }
  return ExitCode::Ok;
}

}  // namespace

ExitCode show_experiment(const Invocation& invocation, net::Transport& transport,
                         const net::ApiResponse& response, const ExperimentConsole& console) {
  const bool as_json = invocation.globals.json;
  const auto body = json::parse(response.body, nullptr, false);
  if (as_json) {
    print_body(console.out, response.body);
  } else if (!body.is_object()) {
    console.err << fmt::format("error: the manager's answer is not a JSON object (HTTP {})\n",
                               response.status);
    return ExitCode::Other;
  }
  const auto& options = invocation.experiment;
  if (!as_json) {
    switch (options.action) {
      case ExperimentOptions::Action::Created:
        console.out << render::experiment_created(body);
        break;
      case ExperimentOptions::Action::List:
        console.out << render::experiment_list(body);
        break;
      case ExperimentOptions::Action::Details:
        console.out << render::experiment_details(body);
        break;
      case ExperimentOptions::Action::Stopping:
        console.out << render::experiment_stopping(body);
        break;
      case ExperimentOptions::Action::Report:
        console.out << render::experiment_report(body);
        break;
      case ExperimentOptions::Action::Imported:
        console.out << render::experiment_imported(body);
        break;
      case ExperimentOptions::Action::Plans:
        console.out << render::experiment_plans(body);
        break;
    }
  }
  if (options.action != ExperimentOptions::Action::Created || !options.wait) {
    return ExitCode::Ok;
  }
  const auto id = body.is_object() ? body.value("id", std::int64_t{0}) : std::int64_t{0};
  if (id <= 0) {
    console.err << "error: the manager's answer names no experiment id\n";
    return ExitCode::Other;
  }
  return follow(id, as_json, transport, console);
}

}  // namespace hamr::cli
