#pragma once

#include <array>
#include <ctime>
#include <string>
#include <string_view>

#include <tl/expected.hpp>

#include "rcss/play_mode.hpp"
#include "sim/log/log_file.hpp"
#include "sim/log/log_name.hpp"
#include "sim/world/world.hpp"

namespace hamr::sim::log {

// The RCG game log (§10.1), text format ULG4/5/6 by game_log_version. Owns
// its LogFile; every write appends to a memory buffer (flushed in 64 KiB
// chunks), so a step never waits on the disk for more than one buffered
// write. One per match, driven by the match loop; not thread-safe.
//
// Lifecycle: open() → write_header() → record_step() after every simulation
// step (and write_msg() as messages arise) → close().
class GameLog {
 public:
  // Opens game_log_dir/incomplete.rcg (game_log_fixed_name.rcg when
  // game_log_fixed), creating the directory. `start` is the local time of
  // the match start, used for the final name. Errors: unsupported
  // game_log_version (only 4, 5, 6), unwritable path.
  [[nodiscard]] static tl::expected<GameLog, std::string> open(
      const rcss::params::ServerParams& params, const std::tm& start);

  // `ULGn`, the server_param line (all parameters), `player_param_message`
  // (rcss::params::PlayerParams::to_message, passed in as text) and one
  // player_type line per type of `world`.
  void write_header(const world::World& world, std::string_view player_param_message);

  // After a step: a playmode line if the mode changed, a team line if names,
  // scores or penalty tallies changed, then the show line — except during
  // before_kick_off, and only the first cycle of time_over.
  void record_step(const world::World& world);

  // `(msg TIME BOARD "TEXT")`.
  void write_msg(int time, int board, std::string_view text);

  // With record_messages on and outside time_over: `(msg TIME 2 "TEXT")` for
  // a received command or a substitution (TEXT as in the RCL, e.g.
  // `Recv TeamA_1: (dash 100)`). Otherwise nothing.
  void record_message(const world::World& world, std::string_view text);

  // Writes everything buffered to disk.
  void flush();

  // The final `(msg T 1 "(result YYYYMMDDhhmm NAMES)")` and team lines, then
  // closes and (unless game_log_fixed) renames to the dated/undated final
  // name. Returns the final path.
  [[nodiscard]] tl::expected<std::string, std::string> close(const world::World& world,
                                                             const CoachNames& coaches);

  const std::string& path() const { return file_.path(); }

 private:
  GameLog(LogFile file, const rcss::params::ServerParams& params, const std::tm& start);
  void write_step(const world::World& world);

  LogFile file_;
  int version_ = 6;
  bool fixed_ = false;
  bool record_messages_ = false;
  bool dated_ = true;
  std::string dir_;
  std::string date_format_;
  std::tm start_{};
  std::string line_;

  rcss::PlayMode last_mode_ = rcss::PlayMode::Null;
  std::array<std::string, 2> last_names_;
  std::array<int, 2> last_scores_{};
  std::array<int, 2> last_penalties_{};  // taken (scored + missed)
  bool time_over_written_ = false;
};

}  // namespace hamr::sim::log
