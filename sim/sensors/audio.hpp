#pragma once

#include <array>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "rcss/side.hpp"
#include "sim/world/player.hpp"
#include "sim/world/world.hpp"

namespace hamr::sim::sensors {

// Where Audio sends a finished hear message (text without the trailing NUL).
// Implemented by the match loop, which owns the client connections.
class AudioSink {
 public:
  virtual ~AudioSink() = default;
  // To the player in slot `slot` (side_index·11 + unum − 1).
  virtual void to_player(int slot, std::string_view message) = 0;
  // To the trainer (offline coach).
  virtual void to_trainer(std::string_view message) = 0;
  // To the online coach of `side`.
  virtual void to_online_coach(rcss::Side side, std::string_view message) = 0;
};

// The protocol versions and hearing switches of the clients that can hear.
// Player versions come from World (Player::version); the coaches' live here.
struct CoachListeners {
  bool trainer_connected = false;
  bool trainer_ear = false;  // `(ear on)`; the trainer also needs coach or coach_w_referee
  int trainer_version = 3;
  std::array<bool, 2> online_coach_connected{};  // index side_index
  std::array<int, 2> online_coach_version{5, 5};
};

// The per-match aural channel (§3.3, rcssserver audio.cpp): referee
// announcements and online-coach messages go out at once; player and
// trainer says are queued and delivered at the next new_cycle() with the
// hear-capacity rule, random order (attentionto target first) and the
// listeners' ear settings. Owns the queues, the per-listener hearing
// capacities and ear/clang settings; reads World, never mutates it, and
// draws randomness only from the rng it is handed. Not thread-safe.
//
// The caller checks a say before handing it in: the player's say must be
// ≤ say_msg_size characters of the legal charset (rcssserver drops longer
// ones silently), the trainer's and coaches' messages must be parsed.
class Audio {
 public:
  explicit Audio(const rcss::params::ServerParams& params);

  // A new client took player slot `slot`: capacities hear_max, ears
  // complete on / partial off for both teams, clang range 0–0, nothing queued.
  void reset_listener(int slot);

  // `(ear on|off [our|opp|left|right] [complete|partial])` resolved to an
  // absolute side (nullopt = both sides); `complete`/`partial` say which of
  // the two kinds the switch sets.
  void set_ear(int slot, bool on, std::optional<rcss::Side> side, bool complete, bool partial);

  // The `(clang (ver MIN MAX))` range a player declared.
  void set_clang_range(int slot, int min_version, int max_version);

  // Player `speaker` said `message` this cycle. Coaches (trainer with ear on
  // in coach mode, both online coaches) hear it at once; players within
  // audio_cut_dist (positions now) get it queued for the next new_cycle().
  void player_say(const world::World& world, const world::Player& speaker,
                  std::string_view message, const CoachListeners& coaches, AudioSink& sink);

  // The trainer said `message`: every player hears `(hear T coach "MSG")` at
  // the next new_cycle(); online coaches hear `(hear T referee MSG)` at once.
  void trainer_say(const world::World& world, std::string_view message,
                   const CoachListeners& coaches, AudioSink& sink);

  // The online coach of `side` releases the parsed CLANG message `clang`
  // (printed form, e.g. `(freeform "hi")`) whose CLANG version is
  // `clang_version`. Players of that side hear it at once as
  // `(hear T online_coach_left|right CLANG)` — `(unsupported_clang)` instead
  // when their declared range does not cover `clang_version` — and so does
  // the trainer with ear on.
  void online_coach_say(const world::World& world, rcss::Side side, std::string_view clang,
                        int clang_version, const CoachListeners& coaches, AudioSink& sink);

  // A referee announcement (`kick_off_l`, `goal_l_1`…): to every connected
  // player, the trainer with ear on and both online coaches, at once.
  void referee_say(const world::World& world, std::string_view message,
                   const CoachListeners& coaches, AudioSink& sink);

  // Start of cycle world.time (right after sense_body): refills each
  // listener's capacities by hear_inc up to hear_max, then delivers the
  // queued trainer says, self says and other players' says with TIME =
  // world.time, and empties the queues.
  void new_cycle(const world::World& world, std::mt19937& rng, AudioSink& sink);

 private:
  struct Heard {
    int speaker = 0;  // slot
    std::string message;
  };
  struct Listener {
    int capacity_team = 0;
    int capacity_opponent = 0;
    std::array<bool, 2> complete{true, true};  // index side_index of the speaker
    std::array<bool, 2> partial{false, false};
    int clang_min = 0;
    int clang_max = 0;
    std::vector<Heard> heard;  // said last cycle, within range
  };

  bool trainer_hears(const world::World& world, const CoachListeners& coaches) const;
  void deliver_queued(const world::World& world, int slot, const world::Player& listener_player,
                      Listener& listener, const Heard& heard, AudioSink& sink);
  void deliver_now(const world::World& world, int slot, const world::Player& listener_player,
                   Listener& listener, const world::Player& speaker, std::string_view message,
                   AudioSink& sink);

  int hear_max_;
  std::array<Listener, 22> listeners_;
  std::vector<std::string> trainer_says_;
  std::vector<Heard> self_says_;  // speaker = slot of the listener itself
  std::string buffer_;
};

}  // namespace hamr::sim::sensors
