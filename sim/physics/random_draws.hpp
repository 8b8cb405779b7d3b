#pragma once

#include <algorithm>
#include <random>

// The simulator's random draws. Each takes the world's one generator, so a
// seed fixes a whole match.
namespace hamr::sim::physics {

// A uniform draw from [low, high); `low` when the range is empty.
inline double uniform(std::mt19937 &rng, double low, double high) {
  if (high <= low) {
    return low;
  }
  return std::uniform_real_distribution<double>(low, high)(rng);
}

// True with `probability`, clamped to [0, 1].
inline bool chance(std::mt19937 &rng, double probability) {
  return std::bernoulli_distribution(std::clamp(probability, 0.0, 1.0))(rng);
}

} // namespace hamr::sim::physics
