#include "sim/referee/rules/foul_rule.hpp"

#include <cmath>
#include <numbers>
#include <optional>
#include <random>

#include "sim/referee/modes.hpp"
#include "sim/referee/pitch_areas.hpp"
#include "sim/referee/referee.hpp"
#include "sim/world/field.hpp"

namespace hamr::sim::referee::rules {

namespace {

using rcss::PlayMode;

constexpr double kPi = std::numbers::pi;

struct Verdict {
  bool charge = false;
  bool yellow = false;
  bool red = false;
};

double normalize(double a) {
  while (a > kPi) a -= 2.0 * kPi;
  while (a < -kPi) a += 2.0 * kPi;
  return a;
}

// rcssserver Referee::checkFoul: which opponents of `tackler` had the ball,
// whether the tackle came from behind a dashing player, and what the
// referee saw. An intentional foul freezes every such opponent.
Verdict judge(world::World& world, const world::Player& tackler, bool foul) {
  Verdict verdict;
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

}  // namespace

void FoulRule::on_tackle(Referee& referee, const world::Player& tackler, bool foul) {
  world::World& world = referee.world();
  if (modes::is_penalty_shoot_out(world.play_mode) || world.params.keepaway) {
    return;
  }
  const Verdict verdict = judge(world, tackler, foul);
  if (!verdict.charge && !verdict.yellow && !verdict.red) {
    return;
  }
  Eigen::Vector2d pos = pitch_areas::truncate_to_pitch(tackler.pos);
  pos = pitch_areas::move_out_of_goal_area(std::nullopt, pos);
  pos = pitch_areas::move_out_of_penalty(rcss::opposite(tackler.side), pos);
  world.ball_holder.reset();
  after_foul_ = 0;
  referee.place_ball_and_change_mode(
      modes::for_side(tackler.side, PlayMode::FoulChargeL, PlayMode::FoulChargeR), pos);
  world::Player& offender = world.player(tackler.side, tackler.unum);
  if (verdict.red) {
    referee.red_card(offender);
  } else if (verdict.yellow) {
    referee.yellow_card(offender);
  }
}

void FoulRule::analyse(Referee& referee) {
  const world::World& world = referee.world();
  const PlayMode pm = world.play_mode;
  std::optional<rcss::Side> offender;
  if (pm == PlayMode::FoulChargeL || pm == PlayMode::FoulPushL) offender = rcss::Side::Left;
  if (pm == PlayMode::FoulChargeR || pm == PlayMode::FoulPushR) offender = rcss::Side::Right;
  if (!offender) {
    return;
  }
  ++after_foul_;
  if (after_foul_ > world::kStoppageWait - world::kClearTime) {
    referee.clear_players_from_ball(*offender);
  }
  if (after_foul_ > world::kStoppageWait) {
    const rcss::Side other = rcss::opposite(*offender);
    const bool indirect =
        pitch_areas::in_penalty_area(*offender, world.ball.pos, world.params.ball_size);
    referee.change_play_mode(indirect ? modes::for_side(other, PlayMode::IndirectFreeKickL,
                                                        PlayMode::IndirectFreeKickR)
                                      : modes::for_side(other, PlayMode::FreeKickL,
                                                        PlayMode::FreeKickR));
  }
}

void FoulRule::on_play_mode_change(Referee&, PlayMode mode) {
  if (mode == PlayMode::FoulChargeL || mode == PlayMode::FoulChargeR ||
      mode == PlayMode::FoulPushL || mode == PlayMode::FoulPushR) {
    after_foul_ = 0;
  }
}

}  // namespace hamr::sim::referee::rules
