#include "cli/watch/watch_screen.hpp"

#include <fmt/format.h>

#include "cli/render/text.hpp"

namespace hamr::cli::watch {
namespace {

using nlohmann::json;

std::string text(const json& object, const char* key) { return render::field(object, key); }

int integer(const json& object, const char* key, int fallback) {
  if (object.is_object()) {
    const auto it = object.find(key);
    if (it != object.end() && it->is_number_integer()) {
      return it->get<int>();
    }
  }
  return fallback;
}

}  // namespace

bool is_final_status(const std::string& status) {
  return status == "finished" || status == "failed" || status == "aborted" || status == "stopped";
}

WatchScreen::WatchScreen(int match, const json& match_json) : match_(match) {
  const json left = match_json.value("left", json::object());
  const json right = match_json.value("right", json::object());
  left_name_ = left.value("name", "left");
  right_name_ = right.value("name", "right");
  left_score_ = integer(left, "score", 0);
  right_score_ = integer(right, "score", 0);
  status_ = match_json.value("status", "");
  cycle_ = integer(match_json, "cycle", 0);
  if (match_json.contains("play_mode") && match_json["play_mode"].is_string()) {
    play_mode_ = match_json["play_mode"].get<std::string>();
  }
}

bool WatchScreen::final() const { return is_final_status(status_); }

bool WatchScreen::log(std::string line) {
  if (!log_.empty() && log_.back() == line) {
    return false;
  }
  log_.push_back(std::move(line));
  while (log_.size() > kLogLines) {
    log_.pop_front();
  }
  return true;
}

bool WatchScreen::apply_telemetry(const std::string& robot, const json& event) {
  const std::string kind = event.value("event", "");
  const std::string cycle = text(event, "cycle");
  if (kind == "bid") {
    const auto key = std::make_tuple(robot, integer(event, "task", -1), integer(event, "unum", -1));
    const double utility = event.contains("utility") && event["utility"].is_number()
                               ? event["utility"].get<double>()
                               : -1.0;
    const auto it = last_bid_.find(key);
    if (it != last_bid_.end() && it->second == utility) {
      return false;
    }
    last_bid_[key] = utility;
    return log(fmt::format("{:>5} {:<8} bid    task {} by {} utility {}{}", cycle, robot,
                           text(event, "task"), text(event, "unum"), text(event, "utility"),
                           event.value("own", false) ? " (own)" : ""));
  }
  if (kind == "award") {
    return log(fmt::format("{:>5} {:<8} award  task {} to {}{}", cycle, robot, text(event, "task"),
                           text(event, "assignees"),
                           event.value("reassigned", false) ? " (reassigned)" : ""));
  }
  if (kind == "task_state") {
    const std::string reason = text(event, "reason");
    return log(fmt::format("{:>5} {:<8} task   {} {} -> {}{}", cycle, robot, text(event, "task"),
                           text(event, "from"), text(event, "to"),
                           reason.empty() || reason == "-" ? "" : " (" + reason + ")"));
  }
  if (kind == "replan") {
    return log(fmt::format("{:>5} {:<8} replan {}", cycle, robot, text(event, "reason")));
  }
  return false;
}

WatchScreen::Update WatchScreen::apply(const json& message) {
  if (!message.is_object() || integer(message, "match", match_) != match_) {
    return Update::Ignored;
  }
  const std::string type = message.value("type", "");
  if (type == "frame") {
    frame_ = message;
    cycle_ = integer(message, "cycle", cycle_);
    play_mode_ = message.value("play_mode", play_mode_);
    const json score = message.value("score", json::object());
    left_score_ = integer(score, "left", left_score_);
    right_score_ = integer(score, "right", right_score_);
    return Update::Frame;
  }
  if (type == "status") {
    status_ = message.value("status", status_);
    cycle_ = integer(message, "cycle", cycle_);
    const json score = message.value("score", json::object());
    left_score_ = integer(score, "left", left_score_);
    right_score_ = integer(score, "right", right_score_);
    return final() ? Update::Final : Update::Other;
  }
  if (type == "telemetry" && message.contains("event") && message["event"].is_object()) {
    return apply_telemetry(message.value("robot", "?"), message["event"]) ? Update::Other
                                                                          : Update::Ignored;
  }
  if (type == "process") {
    std::string how = text(message, "state");
    if (const auto signal = text(message, "signal"); signal != "-") {
      how += " by signal " + signal;
    } else if (const auto code = text(message, "code"); code != "-") {
      how += " with code " + code;
    }
    if (message.value("killed_by_request", false)) {
      how += " (requested)";
    }
    if (const auto it = message.find("restart_pending"); it != message.end() && it->is_string()) {
      how += ", restart pending: " + it->get<std::string>();
    }
    // A pid while the process lives; an exit says how it ended, or that
    // nothing is known of it (the process was never seen to end).
    const auto pid = text(message, "pid");
    const bool ended = how.find(' ') == std::string::npos &&
                       (how == "exited" || how == "killed");
    if (ended) {
      how += " (exit status unknown)";
    }
    // A replayed process event says its own cycle; a live one happens now.
    log(fmt::format("{:>5} {:<8} robot  {}{}", integer(message, "cycle", cycle_),
                    message.value("robot", "?"), how,
                    pid == "-" ? "" : ", pid " + pid));
    return Update::Other;
  }
  if (type == "task" && message.contains("task") && message["task"].is_object()) {
    // The manager's status of the task, with why it ended once final.
    const auto& task = message["task"];
    std::string status = text(task, "status");
    if (const auto reason = text(task, "end_reason"); reason != "-") {
      status += " (" + reason + ")";
    }
    log(fmt::format("{:>5} {:<8} task   {} {} {}: {}", cycle_, text(task, "side"), text(task, "id"),
                    text(task, "kind"), text(task, "params"), status));
    return Update::Other;
  }
  return Update::Ignored;
}

std::string WatchScreen::render(bool color) const {
  const std::string status = status_.empty() ? "" : status_ + "  ";
  std::string out =
      fmt::format("match {}  {}{} {} : {} {}  {}  cycle {}\n", match_, status, left_name_,
                  left_score_, right_score_, right_name_, play_mode_.empty() ? "-" : play_mode_,
                  render::cycle_clock(json(cycle_)));
  if (has_frame()) {
    out += field_.render(frame_, color);
  } else {
    out += "(no field frame yet)\n";
  }
  if (color) {
    out += fmt::format(
        "\x1b[1;33m{}\x1b[0m left  \x1b[1;36m{}\x1b[0m right  "
        "goalies reversed  o ball\n",
        left_name_, right_name_);
  } else {
    out += fmt::format("{} left: 1-11, G goalie   {} right: a-k, g goalie   o ball\n", left_name_,
                       right_name_);
  }
  if (log_.empty()) {
    out += "no auction activity yet\n";
  }
  for (const auto& line : log_) {
    out += line + '\n';
  }
  if (!footer_.empty()) {
    out += footer_ + '\n';
  }
  return out;
}

}  // namespace hamr::cli::watch
