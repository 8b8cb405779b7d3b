#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "rcss/params/player_params.hpp"
#include "rcss/params/player_type.hpp"
#include "rcss/params/server_params.hpp"

namespace hamr::rcss::params {

// Draws heterogeneous player types exactly as rcssserver 19 does
// (`HeteroPlayer::HeteroPlayer()`): one std::mt19937 seeded once, eight
// trade-off draws per trial in rcssserver's order (a range with min == max
// draws nothing), a trial abandoned at the first out-of-range value, a type
// accepted when its reachable speed lies in (player_speed_max_min − ε,
// player_speed_max + ε), the defaults after 1000 failed trials. For the same
// seed and parameters the types equal rcssserver's, bit for bit, on every
// standard library (the uniform draw is our own copy of libstdc++'s).
//
// Owns its engine and copies of the parameters; not synchronized.
class HeteroGenerator {
 public:
  static constexpr int kMaxTrials = 1000;

  HeteroGenerator(const PlayerParams& player, const ServerParams& server, int seed);

  // The next generated type, numbered `id` (rcssserver draws ids 1, 2, … in
  // order from one engine, so call this in id order).
  [[nodiscard]] PlayerType next(int id);

  // Trials the last next() needed (kMaxTrials + 1 when it fell back to the
  // defaults), for diagnostics.
  int last_trials() const { return last_trials_; }

 private:
  double delta(double min, double max);

  PlayerParams player_;
  ServerParams server_;
  std::mt19937 engine_;
  int last_trials_ = 0;
};

// Types 0…player.player_types−1 for `seed`: type 0 is
// PlayerType::from_defaults(server), the rest come from one HeteroGenerator.
[[nodiscard]] std::vector<PlayerType> generate_player_types(const PlayerParams& player,
                                                            const ServerParams& server, int seed);

// The seed rcssserver uses: player.random_seed when ≥ 0, else the
// simulator's own random seed `server_seed` when ≥ 0, else none (the caller
// then draws one, e.g. from std::random_device, and stores it in
// PlayerParams::random_seed so the player_param message reports it).
std::optional<int> choose_seed(const PlayerParams& player, int server_seed);

// A uniform real in [min, max) from `engine`, computed as libstdc++'s
// std::uniform_real_distribution<double> does with a 32-bit engine (two
// engine outputs, low word first, through generate_canonical). libc++ gives
// the same values; MSVC's does not, hence our own copy.
double uniform_real(std::mt19937& engine, double min, double max);

}  // namespace hamr::rcss::params
