#pragma once

#include <deque>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <tuple>

#include "cli/watch/field_renderer.hpp"

namespace hamr::cli::watch {

// The state of `hamrctl watch` for one match: the latest frame, the match
// status and score, and the last few coordination lines (bids, awards, task
// states, robot processes) from the stream, rendered as one screen. Fed the
// stream's messages (contract: WebSocket /api/v1/stream) in arrival order.
// A value type; not thread-safe.
class WatchScreen {
 public:
  // Coordination lines kept on screen.
  static constexpr std::size_t kLogLines = 6;

  // What a message changed.
  enum class Update {
    // A field frame (counted by --frames).
    Frame,
    // The match reached a final status (finished, failed, aborted, stopped).
    Final,
    // Something else shown on screen (a log line, a non-final status).
    Other,
    // Not for this screen (another match, an event kind not shown).
    Ignored,
  };

  // `match` is the match id; `match_json` its match object (team names,
  // status, score and cycle before the first frame).
  WatchScreen(int match, const nlohmann::json& match_json);

  Update apply(const nlohmann::json& message);

  // True once the match status is final.
  [[nodiscard]] bool final() const;
  [[nodiscard]] bool has_frame() const { return !frame_.is_null(); }

  // The header (match, teams, score, play mode, cycle), the field, the
  // legend and the coordination lines; every line ends with '\n'.
  [[nodiscard]] std::string render(bool color) const;

  // A last line under the coordination lines (an interactive replay's
  // keys); empty for none.
  void set_footer(std::string footer) { footer_ = std::move(footer); }

 private:
  // Appends a coordination line unless it repeats the last; true if added.
  bool log(std::string line);
  // Logs a bid, award, task_state or replan event; true if a line was added.
  bool apply_telemetry(const std::string& robot, const nlohmann::json& event);

  int match_;
  std::string left_name_;
  std::string right_name_;
  std::string status_;
  int left_score_ = 0;
  int right_score_ = 0;
  int cycle_ = 0;
  std::string play_mode_;
  nlohmann::json frame_;
  std::deque<std::string> log_;
  // The last bid utility logged per (robot, task, bidder): holders repeat
  // their bid every cycle, and only changes are worth a line.
  std::map<std::tuple<std::string, int, int>, double> last_bid_;
  FieldRenderer field_;
  std::string footer_;
};

// True for the statuses after which a match changes no more.
[[nodiscard]] bool is_final_status(const std::string& status);

}  // namespace hamr::cli::watch
