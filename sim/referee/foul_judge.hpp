#pragma once

#include "sim/world/world.hpp"

namespace hamr::sim::referee {

// What the referee saw of a successful tackle.
struct FoulVerdict {
  bool charge = false;
  bool yellow = false;
  bool red = false;
};

// rcssserver Referee::checkFoul for a successful tackle by `tackler`: for
// every opponent with the ball kickable, an intentional `foul` freezes that
// player for foul_cycles and is seen with the tackler's
// foul_detect_probability; a tackle from behind a player who dashed this or
// the last cycle and faces away is a charge (unintentional, seen with that
// probability) or a yellow card (intentional and seen), red instead with
// red_card_probability. Draws from world.rng.
FoulVerdict judge_tackle(world::World& world, const world::Player& tackler, bool foul);

}  // namespace hamr::sim::referee
