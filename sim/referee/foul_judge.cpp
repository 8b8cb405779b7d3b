#include "sim/referee/foul_judge.hpp"

#include <cmath>
#include <numbers>
#include <random>

namespace hamr::sim::referee {

namespace {

constexpr double kPi = std::numbers::pi;

double normalize(double a) {
  while (a > kPi) a -= 2.0 * kPi;
  while (a < -kPi) a += 2.0 * kPi;
  return a;
}

}  // namespace

FoulVerdict judge_tackle(world::World& world, const world::Player& tackler, bool foul) {
  FoulVerdict verdict;
  const rcss::params::ServerParams& p = world.params;
  std::bernoulli_distribution detect(world.type_of(tackler).foul_detect_probability);
  std::bernoulli_distribution red(p.red_card_probability);
  const Eigen::Vector2d to_ball = world.ball.pos - tackler.pos;
  const double ball_dist2 = to_ball.squaredNorm();
  const double ball_angle = std::atan2(to_ball.y(), to_ball.x());
  const double tackler_size = world.type_of(tackler).player_size;
  for (world::Player& other : world.players) {
    if (!other.connected || other.sent_off || other.side == tackler.side) continue;
    const double area = world.type_of(other).kickable_area(p);
    if ((world.ball.pos - other.pos).squaredNorm() > area * area) continue;
    bool seen = false;
    if (foul) {
      other.foul_charged_cycles = p.foul_cycles;
      other.body_command_done = true;
      other.state |= world::state_bits::kFoulCharged;
      if (detect(world.rng)) {
        seen = true;
        verdict.charge = true;
      }
    }
    if (!other.dashed_this_cycle && !other.dashed_last_cycle) continue;
    const Eigen::Vector2d rel = other.pos - tackler.pos;
    if (rel.squaredNorm() > ball_dist2) continue;
    const double c = std::cos(-ball_angle);
    const double s = std::sin(-ball_angle);
    const Eigen::Vector2d rotated(c * rel.x() - s * rel.y(), s * rel.x() + c * rel.y());
    if (rotated.x() < 0.0 ||
        std::fabs(rotated.y()) > world.type_of(other).player_size + tackler_size) {
      continue;
    }
    if (std::fabs(normalize(other.body - ball_angle)) > kPi * 0.5) continue;
    if (foul) {
      if (seen) {
        verdict.yellow = true;
        if (red(world.rng)) {
          verdict.yellow = false;
          verdict.red = true;
        }
      }
    } else if (detect(world.rng)) {
      verdict.charge = true;
      if (red(world.rng)) {
        verdict.yellow = true;
      }
    }
  }
  return verdict;
}


}  // namespace hamr::sim::referee
