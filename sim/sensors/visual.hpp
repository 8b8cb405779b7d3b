#pragma once

#include <random>
#include <string>

#include "sim/world/player.hpp"
#include "sim/world/world.hpp"

namespace hamr::sim::sensors {

// Appends the `(see TIME …)` message `observer` receives now (§3.1): the
// landmarks in §6.2 order, the ball, the other enabled players (left 1–11
// then right 1–11), then the lines, in the observer's protocol version
// (observer.version, 7–19; older versions get the v7 format with long names
// for v < 6 not supported) and view quality, with the quantisation or
// Gaussian distance model, the focus point (v18+) and random dropping of
// velocity/number/team information drawn from `rng` (pass the World's rng).
// No trailing NUL. Reads `world` only.
void render_see(std::string& out, const world::World& world, const world::Player& observer,
                std::mt19937& rng);

// rcssserver's quantisation of a distance: exp(round(ln(d + 1e-10)/step)·step).
double quantize_log(double distance, double step);

// The distance the default model reports (§3.1.4): with the focus point at
// distance `focus_dist` from the object, max(0, d − ((f − q(f)) + (d − q(d)))/2)
// rounded to 0.1.
double observed_distance(double distance, double focus_dist, double step);

}  // namespace hamr::sim::sensors
