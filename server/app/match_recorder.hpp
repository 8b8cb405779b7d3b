#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "server/experiment/possession.hpp"
#include "server/match/match_observer.hpp"
#include "server/net/event_hub.hpp"
#include "server/store/telemetry_fields.hpp"
#include "server/store/telemetry_writer.hpp"

namespace hamr::server::app {

// The topic of one match's stream messages ("match/7").
[[nodiscard]] std::string match_topic(std::int64_t match);

// ISO 8601 UTC with seconds, "2026-12-15T02:00:00Z".
[[nodiscard]] std::string iso_time(std::chrono::system_clock::time_point time);

// The contract's stream status message of a match object (from the store
// or live).
[[nodiscard]] nlohmann::json status_message(const nlohmann::json& match);

// The MatchObserver of one match: turns what the runner reports into store
// writes (through the single TelemetryWriter: telemetry lines, match and
// robot rows, history events) and stream messages on the EventHub (the
// match's topic; status messages also on the all-matches topic).
// From frames it derives the play_mode and goal events and keeps the match
// row's cycle, play mode and score current (every play-mode change, every
// goal and every kCycleUpdate cycles), with each robot's stamina from the
// frames. Status and process changes are committed before their stream
// message is published, so a client reacting to one reads the same state:
// the runner's strand does not wait for that commit; the writer hands the
// result back (call_then) and the message goes out on `post` once the
// commit landed. A change whose batch was rolled back is written again (at
// most kWriteAttempts times); one never stored is logged and never
// published, so the stream announces only what the store holds. A task_state
// line publishes the task object once the writer has committed it (looked
// up through `task_lookup`, run on `post`, off the runner's strand), when the
// stored status or assignees changed: the store applies the task lifecycle,
// the stream shows what it decided. When the match ends, its open tasks
// expire and each is published before the final status message, and then
// `ended` (if any) is called with the final MatchInfo, on `post`.
//
// Create it with std::make_shared (writes in flight hold it). Borrows the
// writer and the hub (both outlive every runner). Called only from its
// runner's strand; `post` must run its jobs one at a time in the order
// posted (a strand), so the messages of one match keep their order; the
// task-status memory has its own mutex as the lookups run elsewhere.
class MatchRecorder : public match::MatchObserver,
                      public std::enable_shared_from_this<MatchRecorder> {
 public:
  static constexpr int kCycleUpdate = 100;
  static constexpr int kWriteAttempts = 3;

  // Fetches the contract's task object of (match, task), or nullopt.
  using TaskLookup = std::function<std::optional<nlohmann::json>(std::int64_t, int)>;
  // Runs a job off the runner's strand, one at a time in the order posted.
  using Post = std::function<void(std::function<void()>)>;
  // Told the match is over, once its final status is stored and published,
  // with the possession its frames showed.
  using Ended =
      std::function<void(const match::MatchInfo&, const experiment::PossessionTally&)>;

  MatchRecorder(std::int64_t match, store::TelemetryWriter& writer, net::EventHub& hub,
                TaskLookup task_lookup, Post post, Ended ended = {});

  void on_status(const match::MatchInfo& match) override;
  void on_frame(long long match_id, const match::Frame& frame) override;
  void on_telemetry(long long match_id, const std::string& robot_id,
                    std::string line) override;
  void on_process(long long match_id, const match::RobotInfo& robot) override;
  void on_restart_pending(long long match_id, const match::RobotInfo& robot) override;
  void on_log(long long match_id, const std::string& kind, const std::string& text) override;

  // Calls `reached(i)` (on the runner's strand) once a frame first shows
  // cycle `cycles[i]` or later; `cycles` ascending. Set before the match
  // starts.
  void watch_cycles(std::vector<int> cycles, std::function<void(std::size_t)> reached);

 private:
  void publish(const nlohmann::json& message, bool droppable) const;
  // Whether any client subscribes to the match's topic now: frames and
  // telemetry messages, the bulk of the stream, are built only then (a
  // client that subscribes later sees the messages from then on anyway).
  [[nodiscard]] bool watched() const;
  // A status message on the match's topic and the all-matches topic.
  void publish_status(const nlohmann::json& message) const;
  // Commits `work` (a Result-returning Recorder job) and then, on `post`,
  // runs `then` with its result; a rolled-back batch is written again up to
  // kWriteAttempts times, and `then` is not run for a write never stored.
  template <class Work, class Then>
  void commit_then(Work work, Then then, int attempt = 1);
  // Publishes the task once the writer committed what is queued (off the
  // strand, through `post`).
  void publish_task(int task);
  // Looks the task up now and publishes it when its status or assignees
  // differ from what was last published.
  void publish_task_now(int task);

  const std::int64_t match_;
  const std::string topic_;  // match_topic(match_)
  store::TelemetryWriter& writer_;
  net::EventHub& hub_;
  TaskLookup task_lookup_;
  Post post_;
  Ended ended_;

  std::optional<match::MatchStatus> last_status_;
  std::optional<std::string> last_play_mode_;
  int left_score_ = 0;
  int right_score_ = 0;
  int last_row_cycle_ = -kCycleUpdate;
  // The match's highest cycle seen in a frame.
  int cycle_ = 0;
  // Each robot's stamina ("left-7") in the latest frame that showed it;
  // written with the periodic match-row update and at the end, not per frame.
  std::map<std::string, double> stamina_;
  experiment::PossessionTally possession_;
  std::vector<int> watched_cycles_;
  std::function<void(std::size_t)> cycle_reached_;
  std::size_t next_watched_ = 0;
  // Reads each telemetry line's event kind in one pass, so the lines that
  // are stored but never published (cycle_stats, heard: most of them) are
  // not parsed into a JSON DOM.
  store::TelemetryFields line_fields_;

  struct PublishedTask {
    std::string state;  // status and assignees as last published
    bool final = false;
  };
  std::mutex task_mutex_;
  std::map<int, std::string> last_reports_;  // the latest distinct task_state line per task
  std::map<int, PublishedTask> published_tasks_;
};

}  // namespace hamr::server::app
