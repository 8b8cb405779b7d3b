#include "server/app/match_recorder.hpp"

#include <fmt/chrono.h>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <ctime>
#include <utility>
#include <vector>

#include "rcss/play_mode.hpp"
#include "server/match/frame.hpp"
#include "server/match/match_state.hpp"
#include "server/store/recorder.hpp"
#include "server/store/task_lifecycle.hpp"

namespace hamr::server::app {

using nlohmann::json;

std::string match_topic(std::int64_t match) { return fmt::format("match/{}", match); }

std::string iso_time(std::chrono::system_clock::time_point time) {
  const std::time_t seconds = std::chrono::system_clock::to_time_t(time);
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  return fmt::format("{:%Y-%m-%dT%H:%M:%SZ}", utc);
}

json status_message(const json& match) {
  return {{"type", "status"},
          {"match", match.value("id", 0)},
          {"status", match.value("status", "")},
          {"score",
           {{"left", match.contains("left") ? match["left"].value("score", 0) : 0},
            {"right", match.contains("right") ? match["right"].value("score", 0) : 0}}},
          {"cycle", match.value("cycle", 0)}};
}

namespace {

bool is_final(match::MatchStatus status) {
  return status == match::MatchStatus::Finished || status == match::MatchStatus::Failed ||
         status == match::MatchStatus::Stopped || status == match::MatchStatus::Aborted;
}

// Work for the writer thread whose failure is logged by the writer: the
// Recorder reports errors as values, which are not worth more than a log
// line at this point (the match goes on).
template <typename F>
std::function<void(store::Recorder&)> record(F&& work) {
  return [work = std::forward<F>(work)](store::Recorder& recorder) { (void)work(recorder); };
}

// A Recorder result whose error is not a storage failure (those throw and
// roll the batch back, and are written again): an unknown match or robot,
// logged; the change is still announced as the runner saw it.
store::Result<void> logged(std::int64_t match, store::Result<void> result) {
  if (!result) {
    spdlog::warn("match {}: {}", match, result.error().message);
  }
  return {};
}

// Stores each robot's last stamina ("left-7" -> stamina) in its row.
void write_stamina(store::Recorder& recorder, std::int64_t match,
                   const std::map<std::string, double>& stamina) {
  for (const auto& [robot, value] : stamina) {
    if (auto id = store::RobotId::parse(robot)) {
      (void)recorder.set_robot_stamina(match, *id, value);
    }
  }
}

// The stream's process message: `robot` as it is after a change.
json process_message(std::int64_t match, const match::RobotInfo& robot) {
  json message = {{"type", "process"},
                  {"match", match},
                  {"robot", robot.id},
                  {"state", match::to_string(robot.state)},
                  {"pid", robot.pid ? json(*robot.pid) : json(nullptr)},
                  {"code", nullptr},
                  {"signal", nullptr},
                  {"killed_by_request", robot.killed_by_request},
                  {"restart_pending",
                   robot.restart_pending ? json(*robot.restart_pending) : json(nullptr)}};
  if (robot.exit) {
    message["code"] = robot.exit->code ? json(*robot.exit->code) : json(nullptr);
    message["signal"] = robot.exit->signal ? json(*robot.exit->signal) : json(nullptr);
  }
  return message;
}

}  // namespace

MatchRecorder::MatchRecorder(std::int64_t match, store::TelemetryWriter& writer,
                             net::EventHub& hub, TaskLookup task_lookup, Post post,
                             Ended ended)
    : match_(match),
      topic_(match_topic(match)),
      writer_(writer),
      hub_(hub),
      task_lookup_(std::move(task_lookup)),
      post_(std::move(post)),
      ended_(std::move(ended)) {}

template <class Work, class Then>
void MatchRecorder::commit_then(Work work, Then then, int attempt) {
  using R = std::invoke_result_t<Work&, store::Recorder&>;
  // The writer's completion runs on its thread: it only decides and posts.
  writer_.call_then(work, std::function<void(R)>([self = shared_from_this(), work, then,
                                                  attempt](R result) mutable {
    if (!result && attempt < kWriteAttempts) {
      spdlog::warn("match {}: write not stored ({}), writing it again", self->match_,
                   result.error().message);
      self->commit_then(std::move(work), std::move(then), attempt + 1);
      return;
    }
    if (!result) {
      spdlog::error("match {}: write not stored after {} attempts, not published: {}",
                    self->match_, attempt, result.error().message);
      return;
    }
    self->post_([then = std::move(then), result = std::move(result)]() mutable {
      then(std::move(result));
    });
  }));
}

void MatchRecorder::publish(const json& message, bool droppable) const {
  hub_.publish(topic_, net::HubMessage::make(message.dump(), droppable));
}

bool MatchRecorder::watched() const { return hub_.subscriber_count(topic_) > 0; }

void MatchRecorder::on_status(const match::MatchInfo& info) {
  store::MatchUpdate update;
  update.status = match::to_string(info.status);
  update.left_score = info.left_score;
  update.right_score = info.right_score;
  update.cycle = std::max(info.cycle, cycle_);
  update.play_mode = info.play_mode;
  update.error = info.error;
  if (info.player_port != 0) {
    update.player_port = info.player_port;
    update.trainer_port = info.trainer_port;
    update.coach_port = info.coach_port;
  }
  if (info.started_at) {
    update.started_at = iso_time(*info.started_at);
  }
  if (info.ended_at) {
    update.ended_at = iso_time(*info.ended_at);
  }
  const bool changed = last_status_ != info.status;
  const bool started = changed && info.status == match::MatchStatus::Running;
  const bool ended = changed && is_final(info.status);
  last_status_ = info.status;
  const std::int64_t id = match_;
  std::map<std::string, double> stamina;
  if (ended) {
    stamina = stamina_;
  }
  auto work = [id, update, started, ended, info,
               stamina](store::Recorder& recorder) -> store::Result<std::vector<int>> {
    auto result = recorder.update_match(id, update);
    std::vector<int> closed;
    if (started) {
      (void)recorder.add_event(id, {info.cycle, std::nullopt, "match_started",
                                    {{"player_port", info.player_port},
                                     {"seed", info.seed ? json(*info.seed) : json(nullptr)}}});
    }
    if (ended) {
      (void)recorder.close_unstarted_robots(id);
      write_stamina(recorder, id, stamina);
      // The match's open tasks end with it (task_lifecycle.hpp).
      auto expired = recorder.expire_open_tasks(
          id, *update.cycle, store::match_end_reason(match::to_string(info.status)));
      if (expired) {
        closed = std::move(*expired);
      }
      (void)recorder.add_event(
          id, {*update.cycle, std::nullopt, "match_finished",
               {{"status", match::to_string(info.status)},
                {"score", {{"left", info.left_score}, {"right", info.right_score}}},
                {"error", info.error ? json(*info.error) : json(nullptr)}}});
    }
    if (!result) {
      // A match row that is gone (never a storage failure: those throw and
      // roll back) has nothing to announce but the change itself.
      spdlog::warn("match {}: status not stored: {}", id, result.error().message);
    }
    return closed;
  };
  const json message = {{"type", "status"},
                        {"match", match_},
                        {"status", match::to_string(info.status)},
                        {"score", {{"left", info.left_score}, {"right", info.right_score}}},
                        {"cycle", *update.cycle}};
  // A client that reacts to the status message reads the match at once:
  // the message goes out once the row is committed (call_then commits
  // without waiting for the batch window), in the order of the changes. The
  // tasks the end closed go out before it, so a client sees them expired
  // before the match ends.
  commit_then(std::move(work), [self = shared_from_this(), message, ended, info,
                                possession = possession_](store::Result<std::vector<int>> closed) {
    for (const int task : *closed) {
      self->publish_task_now(task);
    }
    self->publish_status(message);
    if (ended && self->ended_) {
      self->ended_(info, possession);
    }
  });
}

void MatchRecorder::publish_status(const json& message) const {
  const auto text = net::HubMessage::make(message.dump());
  hub_.publish(topic_, text);
  hub_.publish(std::string(net::EventHub::kAllTopic), text);
}

void MatchRecorder::watch_cycles(std::vector<int> cycles,
                                 std::function<void(std::size_t)> reached) {
  watched_cycles_ = std::move(cycles);
  cycle_reached_ = std::move(reached);
  next_watched_ = 0;
}

void MatchRecorder::on_frame(long long, const match::Frame& frame) {
  if (watched()) {
    publish(match::frame_to_json(frame, match_), true);
  }
  cycle_ = std::max(cycle_, frame.cycle);
  possession_.add(frame);
  while (cycle_reached_ && next_watched_ < watched_cycles_.size() &&
         cycle_ >= watched_cycles_[next_watched_]) {
    cycle_reached_(next_watched_++);
  }
  for (const match::FramePlayer& player : frame.players) {
    if (player.stamina) {
      stamina_[store::RobotId{match::side_name(player.side), player.unum}.str()] =
          *player.stamina;
    }
  }
  const std::string play_mode(rcss::to_string(frame.play_mode));
  const bool mode_changed = last_play_mode_ != play_mode;
  const bool scored = frame.left_score != left_score_ || frame.right_score != right_score_;
  std::vector<store::NewEvent> events;
  if (mode_changed) {
    events.push_back({frame.cycle, std::nullopt, "play_mode",
                      {{"from", last_play_mode_ ? json(*last_play_mode_) : json(nullptr)},
                       {"to", play_mode}}});
    last_play_mode_ = play_mode;
  }
  if (scored) {
    const char* side = frame.left_score != left_score_ ? "left" : "right";
    events.push_back({frame.cycle, std::nullopt, "goal",
                      {{"side", side},
                       {"team", frame.left_score != left_score_ ? frame.left_team
                                                                : frame.right_team},
                       {"score", {{"left", frame.left_score}, {"right", frame.right_score}}}}});
    left_score_ = frame.left_score;
    right_score_ = frame.right_score;
  }
  if (!mode_changed && !scored && frame.cycle - last_row_cycle_ < kCycleUpdate) {
    return;
  }
  last_row_cycle_ = frame.cycle;
  store::MatchUpdate update;
  update.cycle = frame.cycle;
  update.play_mode = play_mode;
  update.left_score = frame.left_score;
  update.right_score = frame.right_score;
  const std::int64_t id = match_;
  writer_.post(record([id, update, events = std::move(events),
                       stamina = stamina_](store::Recorder& recorder) {
    for (const auto& event : events) {
      (void)recorder.add_event(id, event);
    }
    write_stamina(recorder, id, stamina);
    return recorder.update_match(id, update);
  }));
}

void MatchRecorder::on_telemetry(long long, const std::string& robot_id, std::string text) {
  const bool watching = watched();
  // Unwatched, only a task_state line has work left here, and one holds
  // "task_state" as written, or escapes (a "\u" JSON may spell it with):
  // any other line needs no parse, and goes to the store as it is.
  if (!watching && text.find("task_state") == std::string::npos &&
      text.find("\\u") == std::string::npos) {
    writer_.submit(match_, robot_id, std::move(text));
    return;
  }
  writer_.submit(match_, robot_id, text);
  const std::string_view line = text;
  if (line_fields_.parse(line) != store::TelemetryFields::Shape::Object) {
    return;
  }
  const auto* kind_field = line_fields_.find("event");
  const std::string_view kind = kind_field != nullptr &&
                                        kind_field->type == store::TelemetryFields::Type::String
                                    ? kind_field->text
                                    : std::string_view();
  if (kind == "cycle_stats" || kind == "heard") {
    return;
  }
  // Nobody watches the match: nothing to build for the stream but what a
  // task_state line does for the task's own message.
  const bool is_task_state = kind == "task_state";
  if (!watching && !is_task_state) {
    return;
  }
  const json event = json::parse(line, nullptr, false);
  if (watching) {
    hub_.publish(topic_, net::HubMessage::make(json{{"type", "telemetry"},
                                                    {"match", match_},
                                                    {"robot", robot_id},
                                                    {"event", event}}
                                                   .dump(),
                                               false, std::string(kind)));
  }
  if (!is_task_state) {
    return;
  }
  const auto task = event.find("task");
  const auto to = event.find("to");
  if (task == event.end() || !task->is_number_integer() || to == event.end() ||
      !to->is_string()) {
    return;
  }
  {
    // Several robots report each change: one lookup per distinct report,
    // none once the task was published final (nothing changes it then).
    std::lock_guard lock(task_mutex_);
    const int id = task->get<int>();
    if (const auto published = published_tasks_.find(id);
        published != published_tasks_.end() && published->second.final) {
      return;
    }
    const auto assignees = event.find("assignees");
    std::string report = to->get<std::string>();
    if (assignees != event.end()) {
      report += assignees->dump();
    }
    auto& last = last_reports_[id];
    if (last == report) {
      return;
    }
    last = std::move(report);
  }
  publish_task(task->get<int>());
}

void MatchRecorder::publish_task(int task) {
  // The task row changes with the writer's commit of the line just
  // submitted, so the lookup runs after that commit, on `post`.
  commit_then([](store::Recorder&) -> store::Result<void> { return {}; },
              [self = shared_from_this(), task](store::Result<void>) {
                self->publish_task_now(task);
              });
}

void MatchRecorder::publish_task_now(int task) {
  // Looked up and published under the lock, so the messages of one task go
  // out in the order of the store's states; a report that did not move the
  // stored task (the lifecycle refused it) publishes nothing.
  std::lock_guard lock(task_mutex_);
  auto object = task_lookup_(match_, task);
  if (!object) {
    return;
  }
  const std::string state =
      json{{"status", (*object)["status"]}, {"assignees", (*object)["assignees"]}}.dump();
  auto& published = published_tasks_[task];
  if (published.state == state) {
    return;
  }
  published.state = state;
  published.final = object->value("final", false);
  publish({{"type", "task"}, {"match", match_}, {"task", *object}}, false);
}

void MatchRecorder::on_process(long long, const match::RobotInfo& robot) {
  auto id = store::RobotId::parse(robot.id);
  if (!id) {
    return;
  }
  // Like a status change, a process change is committed before its message
  // goes out, so GET robots agrees with a client that just saw it.
  const std::int64_t match = match_;
  auto announce = [self = shared_from_this(), message = process_message(match_, robot)](auto) {
    self->publish(message, false);
  };
  if (robot.state == match::RobotState::Running && robot.pid) {
    commit_then(
        [match, id = *id, pid = *robot.pid, cycle = robot.last_cycle](store::Recorder& recorder) {
          return logged(match, recorder.robot_started(match, id, pid, cycle));
        },
        announce);
  } else if (robot.state == match::RobotState::Exited ||
             robot.state == match::RobotState::Killed) {
    store::ProcessExit exit;
    if (robot.exit) {
      exit.code = robot.exit->code;
      exit.signal = robot.exit->signal;
      exit.cycle = robot.exit->cycle;
    }
    exit.killed_by_request = robot.killed_by_request;
    commit_then(
        [match, id = *id, exit](store::Recorder& recorder) {
          return logged(match, recorder.robot_exited(match, id, exit));
        },
        announce);
  } else {
    // Nothing to store (starting): the message keeps its place after the
    // changes queued before it.
    commit_then([](store::Recorder&) -> store::Result<void> { return {}; }, announce);
  }
}

void MatchRecorder::on_restart_pending(long long, const match::RobotInfo& robot) {
  auto id = store::RobotId::parse(robot.id);
  if (!id) {
    return;
  }
  // No process change to store yet (the old process's exit is stored when
  // it comes): an event for the history — the restart waits, with why, or
  // a kill dropped it — and the robot as it is now on the stream.
  const std::int64_t match = match_;
  const char* kind = robot.restart_pending ? "restart_pending" : "restart_cancelled";
  const std::string reason = robot.restart_pending.value_or("killed on request");
  commit_then(
      [match, id = *id, cycle = cycle_, kind, reason](store::Recorder& recorder) {
        return logged(match, recorder.add_event(match, store::NewEvent{cycle, id, kind,
                                                                       {{"reason", reason}}}));
      },
      [self = shared_from_this(), message = process_message(match_, robot)](auto) {
        self->publish(message, false);
      });
}

void MatchRecorder::on_log(long long, const std::string& kind, const std::string& text) {
  const std::int64_t match = match_;
  writer_.post(record([match, event = store::NewEvent{cycle_, std::nullopt, kind,
                                                      {{"text", text}}}](store::Recorder& recorder) {
    return recorder.add_event(match, event);
  }));
}

}  // namespace hamr::server::app
