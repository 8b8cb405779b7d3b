#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "rcss/params/player_type.hpp"
#include "rcss/params/server_params.hpp"
#include "sim/physics/simulator.hpp"
#include "sim/referee/referee_listener.hpp"
#include "sim/world/world.hpp"
#include "sim/world/world_factory.hpp"

namespace hamr::sim::testing {

// Records everything the referee and the simulation announce.
class RecordingListener final : public referee::RefereeListener {
 public:
  void announce(std::string_view message) override { messages.emplace_back(message); }
  void play_mode_changed(rcss::PlayMode mode) override { modes.push_back(mode); }
  void score_changed() override { ++score_changes; }
  void player_type_changed(rcss::Side side, int unum, int type) override {
    type_changes.push_back(std::string(1, rcss::side_char(side)) + std::to_string(unum) + ":" +
                           std::to_string(type));
  }

  std::vector<std::string> messages;
  std::vector<rcss::PlayMode> modes;
  std::vector<std::string> type_changes;
  int score_changes = 0;
};

// Default parameters with every random source switched off, so tests can
// compare against the model's equations exactly.
inline rcss::params::ServerParams noiseless_params() {
  rcss::params::ServerParams params;
  params.player_rand = 0.0;
  params.ball_rand = 0.0;
  params.kick_rand = 0.0;
  return params;
}

// A World with `type_count` copies of the default type (ids 0…n−1) and both
// team names set; no player connected.
inline world::World make_test_world(const rcss::params::ServerParams& params,
                                    int type_count = 1, unsigned seed = 1) {
  std::vector<rcss::params::PlayerType> types;
  for (int id = 0; id < type_count; ++id) {
    rcss::params::PlayerType type = rcss::params::PlayerType::from_defaults(params);
    type.id = id;
    types.push_back(type);
  }
  world::World w = world::make_world(params, std::move(types), seed);
  w.team(rcss::Side::Left).name = "TeamA";
  w.team(rcss::Side::Right).name = "TeamB";
  return w;
}

// Connects `side`/`unum` and puts it at `pos` facing `body` (radians).
inline world::Player& place(world::World& w, rcss::Side side, int unum, Eigen::Vector2d pos,
                            double body = 0.0, bool goalie = false) {
  world::Player& p = world::connect_player(w, side, unum, goalie, 19);
  p.pos = pos;
  p.body = body;
  p.pending_body = body;
  return p;
}

}  // namespace hamr::sim::testing
