#pragma once

#include <string>

#include <gtest/gtest.h>

#include "rcss/sensors/server_message.hpp"
#include "sim/sensors/sense_body.hpp"
#include "sim/sensors/visual.hpp"
#include "sim/world/world.hpp"

namespace hamr::agent::world::testing {

// Genuine server messages for world-model tests: the simulator's own
// renderers applied to a crafted sim::world::World, read back with the
// protocol parser the robot uses.

inline rcss::sensors::ServerMessage parse(const std::string& text) {
  auto message = rcss::sensors::parse_server_message(text);
  EXPECT_TRUE(message.has_value()) << text;
  return message ? *message : rcss::sensors::ServerMessage{rcss::sensors::Think{}};
}

// The `see` `observer` receives from `world` now (the world's rng draws the
// random parts).
inline rcss::sensors::ServerMessage see_of(sim::world::World& world,
                                           const sim::world::Player& observer) {
  std::string text;
  sim::sensors::render_see(text, world, observer, world.rng);
  return parse(text);
}

inline rcss::sensors::ServerMessage sense_body_of(const sim::world::World& world,
                                                  const sim::world::Player& player) {
  std::string text;
  sim::sensors::render_sense_body(text, world, player);
  return parse(text);
}

}  // namespace hamr::agent::world::testing
