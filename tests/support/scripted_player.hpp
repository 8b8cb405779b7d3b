#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "rcss/side.hpp"
#include "rcss/sensors/see.hpp"

namespace hamr::test_support {

// The brain of one scripted test player, without sockets: it is fed every
// message the server sends and answers with the datagram to send back, if
// any. It moves to a fixed formation spot whenever the rules allow a move,
// chases the ball, kicks it towards the opponent goal, and in synch mode
// sends its one command of the cycle together with (done) on (think); the
// goalie says "hamr" every 100 cycles. Against a real-time server (no
// think) it acts on every see instead.
// A plain object; not thread-safe.
class ScriptedPlayer {
 public:
  ScriptedPlayer(std::string team, bool goalie);

  // The init datagram, `(init TEAM (version 19) [(goalie)])`.
  [[nodiscard]] std::string init_message() const;

  // Feeds one server message (text without the NUL); returns the datagram
  // to send now, if any.
  [[nodiscard]] std::optional<std::string> on_message(std::string_view text);

  bool connected() const { return unum_ > 0; }
  bool finished() const { return finished_; }  // heard time_over
  int unum() const { return unum_; }
  rcss::Side side() const { return side_; }
  int cycles_seen() const { return last_time_; }
  // The play mode the referee announced last ("before_kick_off" at first).
  const std::string& play_mode() const { return play_mode_; }

 private:
  // The command for this cycle, from the latest see.
  std::string decide();
  bool may_move() const;

  std::string team_;
  bool goalie_;
  int unum_ = 0;
  rcss::Side side_ = rcss::Side::Left;
  std::string play_mode_ = "before_kick_off";
  bool moved_ = false;
  std::optional<rcss::sensors::See> see_;
  bool fresh_see_ = false;
  std::string last_command_;
  int last_time_ = 0;
  int last_said_ = -1;
  bool finished_ = false;
  bool synchronous_ = true;  // from server_param's synch_mode
};

}  // namespace hamr::test_support
