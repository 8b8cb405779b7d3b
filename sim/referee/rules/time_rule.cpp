#include "sim/referee/rules/time_rule.hpp"

#include <string_view>

#include <Eigen/Core>

#include "sim/referee/referee.hpp"

namespace hamr::sim::referee::rules {

namespace {

bool team_present(const world::World& world, rcss::Side side) {
  return !world.team(side).name.empty();
}

// rcssserver Stadium::callHalfTime: ball centred, before_kick_off, the clock
// set to the start of the next half; capacity refilled before extra time.
void call_half_time(Referee& referee, int halves_done) {
  world::World& world = referee.world();
  const rcss::params::ServerParams& p = world.params;
  const rcss::Side kick_off_side = halves_done % 2 == 0 ? rcss::Side::Left : rcss::Side::Right;
  referee.place_ball(Eigen::Vector2d::Zero());
  referee.set_set_play_side(kick_off_side);
  referee.change_play_mode(rcss::PlayMode::BeforeKickOff);
  const int half = p.half_time_cycles();
  if (halves_done < p.nr_normal_halfs) {
    world.time = half * halves_done;
  } else {
    world.time = half * p.nr_normal_halfs +
                 p.extra_half_time_cycles() * (halves_done - p.nr_normal_halfs);
  }
  world.stoppage_time = 0;
  world.half = halves_done + 1;
  if (halves_done == p.nr_normal_halfs) {
    for (world::Player& player : world.players) {
      if (player.connected && !player.sent_off) {
        player.capacity = p.stamina_capacity;
      }
    }
  }
  referee.place_players_in_their_field();
}

}  // namespace

void TimeRule::analyse(Referee& referee) {
  world::World& world = referee.world();
  const rcss::PlayMode pm = world.play_mode;
  if (pm == rcss::PlayMode::BeforeKickOff || pm == rcss::PlayMode::TimeOver ||
      rcss::is_stoppage(pm)) {
    return;
  }
  const rcss::params::ServerParams& p = world.params;
  const int half = p.half_time_cycles();
  if (half <= 0) {
    return;
  }
  const int normal_time = half * p.nr_normal_halfs;
  const int extra = p.extra_half_time_cycles();
  const int maximum_time = normal_time + extra * p.nr_extra_halfs;
  const bool tied = world.teams[0].score == world.teams[1].score;
  int halves_done = world.half - 1;
  const auto time_up = [&](std::string_view message) {
    referee.announce(message);
    referee.change_play_mode(rcss::PlayMode::TimeOver);
  };

  if (world.time >= maximum_time) {
    if (!(p.penalty_shoot_outs && tied)) {
      time_up("time_up");  // otherwise PenaltyRule starts the shoot-out
    }
  } else if (world.time >= normal_time) {
    const int extra_count = halves_done + 1 - p.nr_normal_halfs;
    if (!team_present(world, rcss::Side::Left) || !team_present(world, rcss::Side::Right)) {
      time_up("time_up_without_a_team");
    } else if (p.golden_goal && !tied) {
      time_up("time_up");
    } else if (world.time >= normal_time + extra * extra_count) {
      if (extra_count == 0 && !tied) {
        time_up("time_up");
      } else {
        ++halves_done;
        referee.announce("time_extended");
        call_half_time(referee, halves_done);
      }
    }
  } else if (world.time >= half * (halves_done + 1)) {
    ++halves_done;
    referee.announce("half_time");
    call_half_time(referee, halves_done);
  }
}

}  // namespace hamr::sim::referee::rules
