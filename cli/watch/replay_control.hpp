#pragma once

#include <string>
#include <vector>

namespace hamr::cli::watch {

// The keys of an interactive replay (`hamrctl watch` of a match that is
// over, on a terminal) and what each does: space plays or pauses (at the
// end it plays again from cycle 0), `s` steps the speed through 1x, 4x and
// 16x, `,` and `.` seek 100 cycles back or on, `[` and `]` seek to the
// previous or next event (goals, kills, task awards), `q` quits. A value
// type; pure (the replay loop does the seeking).
class ReplayControl {
 public:
  static constexpr int kSeekCycles = 100;

  // What the replay loop does after a key.
  struct Command {
    enum class Kind {
      // Nothing changed.
      None,
      // Playing, paused or the speed changed: redraw, and pace from now.
      Changed,
      // Go to `cycle`.
      Seek,
      Quit,
    };
    Kind kind = Kind::None;
    int cycle = 0;
  };

  // `speed` the one to start at; `events` the cycles to seek to, any
  // order; `last_cycle` the match's last cycle.
  ReplayControl(int speed, std::vector<int> events, int last_cycle);

  // The key pressed while the replay shows `cycle`.
  [[nodiscard]] Command key(char key, int cycle);
  // The frames ran out: the replay pauses at the end (space then plays
  // again from cycle 0, whatever cycle the log's last frame had).
  void ended() {
    playing_ = false;
    at_end_ = true;
  }

  [[nodiscard]] bool playing() const { return playing_; }
  [[nodiscard]] int speed() const { return speed_; }
  // "replay: playing at 4x  space pause  s speed  , . 100 cycles  [ ] event  q quit".
  [[nodiscard]] std::string status_line() const;

 private:
  int speed_;
  std::vector<int> events_;
  int last_cycle_;
  bool playing_ = true;
  bool at_end_ = false;
};

}  // namespace hamr::cli::watch
