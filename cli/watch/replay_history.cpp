#include "cli/watch/replay_history.hpp"

#include <algorithm>
#include <set>
#include <tuple>

#include <fmt/format.h>

namespace hamr::cli::watch {
namespace {

using nlohmann::json;

constexpr int kPage = 1000;

int cycle_of(const json& message) {
  const json& event = message.contains("event") ? message["event"] : message;
  return event.value("cycle", 0);
}

// A history row's robot ("left-7") and its side.
std::string side_of(const json& row) {
  const std::string robot = row.value("robot", "");
  return robot.substr(0, robot.find('-'));
}

json telemetry(int match, const std::string& robot, json event) {
  return json{{"type", "telemetry"}, {"match", match}, {"robot", robot}, {"event", std::move(event)}};
}

// A stored robot_* event as the stream's process message, its state in
// words (started, restarted, killed, exited) and the cycle it happened.
json process_message(int match, const json& event) {
  const std::string kind = event.value("kind", "");
  const json data = event.value("data", json::object());
  json message{{"type", "process"},
               {"match", match},
               {"robot", event.value("robot", "?")},
               {"state", kind.substr(kind.find('_') + 1)},
               {"cycle", event.value("cycle", 0)}};
  for (const char* key : {"pid", "code", "signal"}) {
    if (data.contains(key) && !data[key].is_null()) {
      message[key] = data[key];
    }
  }
  if (kind == "robot_killed") {
    message["killed_by_request"] = true;
  }
  return message;
}

}  // namespace

ReplayHistory::ReplayHistory(net::Transport& transport, int match, int from)
    : transport_(transport),
      match_(match),
      window_from_(std::max(0, from) / kWindowCycles * kWindowCycles) {}

tl::expected<json, ReplayError> ReplayHistory::get(const std::string& target) {
  auto response = transport_.send({"GET", target, std::nullopt});
  if (!response) {
    return tl::make_unexpected(ReplayError(response.error()));
  }
  if (response->status / 100 != 2) {
    return tl::make_unexpected(ReplayError(*response));
  }
  auto body = json::parse(response->body, nullptr, false);
  if (!body.is_object()) {
    return tl::make_unexpected(ReplayError(net::TransportError{
        net::TransportError::Kind::Io, "the manager's answer to " + target + " is not JSON", {}}));
  }
  return body;
}

tl::expected<std::vector<json>, ReplayError> ReplayHistory::all_rows(const std::string& target) {
  std::vector<json> rows;
  for (int offset = 0;; offset += kPage) {
    auto page = get(fmt::format("{}&limit={}&offset={}", target, kPage, offset));
    if (!page) {
      return tl::make_unexpected(page.error());
    }
    const json items = page->value("items", json::array());
    rows.insert(rows.end(), items.begin(), items.end());
    if (items.size() < static_cast<std::size_t>(kPage) ||
        offset + kPage >= page->value("total", 0)) {
      return rows;
    }
  }
}

void ReplayHistory::queue(json message) {
  const int cycle = cycle_of(message);
  const auto at = std::upper_bound(pending_.begin(), pending_.end(), cycle,
                                   [](int c, const json& m) { return c < cycle_of(m); });
  pending_.insert(at, std::move(message));
}

tl::expected<void, ReplayError> ReplayHistory::load() {
  const std::string base = fmt::format("/api/v1/matches/{}", match_);
  auto tasks = get(fmt::format("{}/tasks?limit={}", base, kMaxTasks));
  if (!tasks) {
    return tl::make_unexpected(tasks.error());
  }
  for (const auto& item : tasks->value("items", json::array())) {
    auto task = get(fmt::format("{}/tasks/{}", base, item.value("id", 0)));
    if (!task) {
      return tl::make_unexpected(task.error());
    }
    // The lifecycle the manager applied, each status once.
    std::string status;
    for (const auto& event : task->value("events", json::array())) {
      const std::string to = event.value("to", "");
      if (!event.value("applied", true) || to == status || event.value("cycle", 0) < window_from_) {
        continue;
      }
      queue(telemetry(match_, event.value("robot", "?"),
                      json{{"event", "task_state"},
                           {"cycle", event.value("cycle", 0)},
                           {"task", task->value("id", 0)},
                           {"from", event.contains("from") && event["from"].is_string()
                                        ? event["from"]
                                        : (status.empty() ? json() : json(status))},
                           {"to", to},
                           {"reason", event.value("reason", "")}}));
      status = to;
    }
  }
  for (const char* kind : {"robot_started", "robot_restarted", "robot_killed", "robot_exited"}) {
    auto events = all_rows(fmt::format("{}/events?kind={}&from={}", base, kind, window_from_));
    if (!events) {
      return tl::make_unexpected(events.error());
    }
    for (const auto& event : *events) {
      queue(process_message(match_, event));
    }
  }
  return {};
}

tl::expected<void, ReplayError> ReplayHistory::read_window() {
  const std::string range = fmt::format("from={}&to={}", window_from_,
                                        window_from_ + kWindowCycles - 1);
  auto bids = all_rows(fmt::format("/api/v1/matches/{}/bids?{}", match_, range));
  if (!bids) {
    return tl::make_unexpected(bids.error());
  }
  for (const auto& bid : *bids) {
    // Each team-mate reports the bids it hears: the bidder's own report stands for all.
    if (!bid.value("own", false)) {
      continue;
    }
    queue(telemetry(match_, bid.value("robot", "?"),
                    json{{"event", "bid"},
                         {"cycle", bid.value("cycle", 0)},
                         {"task", bid.value("task", 0)},
                         {"unum", bid.value("bidder", 0)},
                         {"utility", bid.value("utility", json())},
                         {"own", true}}));
  }
  auto awards = all_rows(fmt::format("/api/v1/matches/{}/awards?{}", match_, range));
  if (!awards) {
    return tl::make_unexpected(awards.error());
  }
  std::set<std::tuple<std::string, int, int, std::string>> seen;
  for (const auto& award : *awards) {
    const json assignees = award.value("assignees", json::array());
    if (!seen.emplace(side_of(award), award.value("task", 0), award.value("cycle", 0),
                      assignees.dump())
             .second) {
      continue;
    }
    queue(telemetry(match_, award.value("robot", "?"),
                    json{{"event", "award"},
                         {"cycle", award.value("cycle", 0)},
                         {"task", award.value("task", 0)},
                         {"assignees", assignees},
                         {"reassigned", award.value("reassigned", false)}}));
  }
  window_from_ += kWindowCycles;
  return {};
}

tl::expected<std::vector<json>, ReplayError> ReplayHistory::until(int cycle) {
  while (window_from_ <= cycle) {
    if (auto read = read_window(); !read) {
      return tl::make_unexpected(read.error());
    }
  }
  std::vector<json> out;
  while (!pending_.empty() && cycle_of(pending_.front()) <= cycle) {
    out.push_back(std::move(pending_.front()));
    pending_.pop_front();
  }
  return out;
}

}  // namespace hamr::cli::watch
