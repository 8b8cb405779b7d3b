#pragma once

#include <deque>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <tl/expected.hpp>

#include "cli/net/transport.hpp"
#include "cli/watch/replay_source.hpp"

namespace hamr::cli::watch {

// The stored coordination history of a match that is over, as the live
// stream's messages, so that `hamrctl watch`'s replay shows the same
// coordination lines as the live view at each replayed cycle: each bid
// once (its bidder's own report, `bids`), each award once (the first
// report of the same task, cycle and assignees, `awards`), the task
// lifecycle the manager applied (`tasks/{id}` events, a status repeated by
// team-mates once), and the robots' process events (`events` of kinds
// robot_started, robot_restarted, robot_killed, robot_exited). Tasks and
// process events are read once, at load(); bids and awards a window of
// kWindowCycles cycles at a time, as the replay reaches it (pages of
// 1000 rows). Borrows the transport, which must outlive it. Not
// thread-safe.
class ReplayHistory {
 public:
  static constexpr int kWindowCycles = 300;
  static constexpr int kMaxTasks = 100;

  // `from` is the first cycle whose history is given: a replay that starts
  // later (a seek) needs only the lines just before its first frame.
  ReplayHistory(net::Transport& transport, int match, int from);

  // Reads the tasks and the process events. Call once, before until().
  [[nodiscard]] tl::expected<void, ReplayError> load();

  // The messages of the cycles up to `cycle` not given before, in cycle
  // order (a message's own cycle is in it: the event's `cycle`, or the
  // process message's `cycle`).
  [[nodiscard]] tl::expected<std::vector<nlohmann::json>, ReplayError> until(int cycle);

 private:
  // Every row of GET `target` (a history list), paging by 1000.
  [[nodiscard]] tl::expected<std::vector<nlohmann::json>, ReplayError> all_rows(
      const std::string& target);
  [[nodiscard]] tl::expected<nlohmann::json, ReplayError> get(const std::string& target);
  // Reads the bids and awards of the window starting at window_from_.
  [[nodiscard]] tl::expected<void, ReplayError> read_window();
  void queue(nlohmann::json message);

  net::Transport& transport_;
  int match_;
  int window_from_;
  // Messages read but not given yet, ordered by cycle (stable).
  std::deque<nlohmann::json> pending_;
};

}  // namespace hamr::cli::watch
