#pragma once

#include <string>

#include <Eigen/Core>

#include "rcss/geometry/angles.hpp"
#include "rcss/params/player_type.hpp"
#include "sim/world/world.hpp"

namespace hamr::sim::sensors::testing {

// A World for sensor tests: default parameters, the default player type,
// all 22 slots numbered and unconnected off the pitch, teams "TeamA" (left)
// and "TeamB" (right), rng seeded with `seed`.
inline world::World make_test_world(unsigned seed = 1) {
  world::World w;
  w.player_types = {rcss::params::PlayerType::from_defaults(w.params)};
  for (int i = 0; i < 22; ++i) {
    world::Player& p = w.players[static_cast<std::size_t>(i)];
    p.side = i < 11 ? rcss::Side::Left : rcss::Side::Right;
    p.unum = i % 11 + 1;
    p.pos = {-3.0 * p.unum * rcss::sign(p.side), -37.0};
  }
  w.teams[0].name = "TeamA";
  w.teams[1].name = "TeamB";
  w.rng.seed(seed);
  return w;
}

// Connects the slot of `side`/`unum` at `pos` with global body direction
// `body_deg` (degrees) and protocol `version` (synch see from v18, as the
// server turns it on for those clients).
inline world::Player& join(world::World& w, rcss::Side side, int unum, Eigen::Vector2d pos,
                           double body_deg = 0.0, int version = 19) {
  world::Player& p = w.player(side, unum);
  p.connected = true;
  p.version = version;
  p.synch_see = version >= 18;
  p.pos = pos;
  p.body = rcss::geometry::deg_to_rad(body_deg);
  return p;
}

}  // namespace hamr::sim::sensors::testing
