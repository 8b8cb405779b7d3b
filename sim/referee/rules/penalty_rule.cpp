#include "sim/referee/rules/penalty_rule.hpp"

#include <cmath>
#include <limits>
#include <random>

#include "sim/referee/foul_judge.hpp"
#include "sim/referee/modes.hpp"
#include "sim/referee/pitch_areas.hpp"
#include "sim/referee/referee.hpp"
#include "sim/world/field.hpp"

namespace hamr::sim::referee::rules {

namespace {

using rcss::PlayMode;

bool is_result(PlayMode pm) {
  return pm == PlayMode::PenaltyMissL || pm == PlayMode::PenaltyMissR ||
         pm == PlayMode::PenaltyScoreL || pm == PlayMode::PenaltyScoreR;
}
bool is_setup(PlayMode pm) { return pm == PlayMode::PenaltySetupL || pm == PlayMode::PenaltySetupR; }
bool is_ready(PlayMode pm) { return pm == PlayMode::PenaltyReadyL || pm == PlayMode::PenaltyReadyR; }
bool is_taken(PlayMode pm) { return pm == PlayMode::PenaltyTakenL || pm == PlayMode::PenaltyTakenR; }

// Moves `p` onto the circle of `radius` around `centre` if it is outside.
void keep_within(world::Player& p, const Eigen::Vector2d& centre, double radius) {
  const Eigen::Vector2d d = p.pos - centre;
  if (d.norm() > radius) {
    p.pos = centre + d.normalized() * radius;
  }
}

}  // namespace

std::set<int>& PenaltyRule::taken_by(rcss::Side side) {
  return side == rcss::Side::Left ? left_taken_ : right_taken_;
}
const std::set<int>& PenaltyRule::taken_by(rcss::Side side) const {
  return side == rcss::Side::Left ? left_taken_ : right_taken_;
}

void PenaltyRule::start(Referee& referee) {
  world::World& world = referee.world();
  const rcss::params::ServerParams& p = world.params;
  const int half = p.half_time_cycles();
  const int last_cycle = half * p.nr_normal_halfs + p.extra_half_time_cycles() * p.nr_extra_halfs;
  const bool over = (p.half_time < 0 && p.nr_normal_halfs + p.nr_extra_halfs == 0) ||
                    (p.half_time >= 0 && world.time >= last_cycle);
  if (started_ || !p.penalty_shoot_outs || world.play_mode == PlayMode::BeforeKickOff ||
      world.teams[0].score != world.teams[1].score || !over) {
    return;
  }
  started_ = true;
  std::uniform_real_distribution<double> coin(0.0, 1.0);
  goal_ = coin(world.rng) < 0.5 ? rcss::Side::Left : rcss::Side::Right;
  world.ball_holder.reset();
  referee.announce(goal_ == rcss::Side::Left ? "penalty_onfield_l" : "penalty_onfield_r");
  taker_ = coin(world.rng) < 0.5 ? rcss::Side::Left : rcss::Side::Right;
  const rcss::Side keeper_side = rcss::opposite(goal_);
  for (world::Player& player : world.players) {
    if (player.in_play() && player.side == keeper_side && player.goalie) {
      player.pos = {-rcss::sign(goal_) * (world::kPitchHalfLength - 10.0), 10.0};
    }
  }
  next_kick(referee);
}

void PenaltyRule::next_kick(Referee& referee) {
  taker_ = rcss::opposite(taker_);
  const double x = -rcss::sign(goal_) * (world::kPitchHalfLength - referee.world().params.pen_dist_x);
  referee.set_set_play_side(std::nullopt);
  referee.place_ball_and_change_mode(
      modes::for_side(taker_, PlayMode::PenaltySetupL, PlayMode::PenaltySetupR), {x, 0.0});
}

void PenaltyRule::analyse(Referee& referee) {
  start(referee);
  world::World& world = referee.world();
  const PlayMode pm = world.play_mode;
  if (modes::is_penalty_shoot_out(pm)) {
    if (time_over_) {
      referee.change_play_mode(PlayMode::TimeOver);
    } else {
      bool left_ok = players_ready(referee, rcss::Side::Left);
      bool right_ok = players_ready(referee, rcss::Side::Right);
      if (world.params.pen_coach_moves_players && (is_ready(pm) || is_taken(pm))) {
        if (!left_ok) place_players(referee, rcss::Side::Left);
        if (!right_ok) place_players(referee, rcss::Side::Right);
        left_ok = right_ok = true;
      }
      if (timer_ == 0) {
        handle_timeout(referee, left_ok, right_ok);
      } else if (timer_ > 0) {
        handle_timer(referee, left_ok, right_ok);
      }
    }
  }
  prev_ball_ = world.ball.pos;
}

void PenaltyRule::handle_timeout(Referee& referee, bool left_ok, bool right_ok) {
  const PlayMode pm = referee.world().play_mode;
  if (referee.world().params.pen_coach_moves_players && is_setup(pm)) {
    if (!left_ok) place_players(referee, rcss::Side::Left);
    if (!right_ok) place_players(referee, rcss::Side::Right);
    left_ok = right_ok = true;
  }
  if (is_result(pm)) {
    next_kick(referee);
  } else if (left_ok && right_ok) {
    if (pm == PlayMode::PenaltySetupL) {
      referee.change_play_mode(PlayMode::PenaltyReadyL);
    } else if (pm == PlayMode::PenaltySetupR) {
      referee.change_play_mode(PlayMode::PenaltyReadyR);
    } else if (pm == PlayMode::PenaltyTakenL || pm == PlayMode::PenaltyReadyL) {
      miss(referee, rcss::Side::Left);
    } else if (pm == PlayMode::PenaltyTakenR || pm == PlayMode::PenaltyReadyR) {
      miss(referee, rcss::Side::Right);
    }
  } else {
    const bool taker_ok = taker_ == rcss::Side::Left ? left_ok : right_ok;
    foul(referee, taker_ok ? rcss::opposite(taker_) : taker_);
  }
}

void PenaltyRule::handle_timer(Referee& referee, bool left_ok, bool right_ok) {
  world::World& world = referee.world();
  const PlayMode pm = world.play_mode;
  --timer_;
  if (is_result(pm)) {
    referee.place_ball(world.ball.pos);
    return;
  }
  if (left_ok && right_ok) {
    const bool out = std::fabs(world.ball.pos.x()) > world::kPitchHalfLength + world.params.ball_size ||
                     std::fabs(world.ball.pos.y()) > world::kPitchHalfWidth + world.params.ball_size;
    if (pitch_areas::crossed_goal_line(goal_, prev_ball_, world.ball.pos, world.params.ball_size,
                                       world.params.goal_width)) {
      if (is_taken(pm)) {
        score(referee, pm == PlayMode::PenaltyTakenL ? rcss::Side::Left : rcss::Side::Right);
      }
      referee.place_ball(world.ball.pos);
    } else if (out) {
      referee.place_ball(world.ball.pos);
      if (is_taken(pm)) {
        miss(referee, pm == PlayMode::PenaltyTakenL ? rcss::Side::Left : rcss::Side::Right);
      }
    }
  } else if (is_ready(pm) || is_taken(pm)) {
    const bool taker_ok = taker_ == rcss::Side::Left ? left_ok : right_ok;
    foul(referee, taker_ok ? rcss::opposite(taker_) : taker_);
  }
}

void PenaltyRule::on_kick(Referee& referee, const world::Player& kicker) {
  world::World& world = referee.world();
  const PlayMode pm = world.play_mode;
  if (!modes::is_penalty_shoot_out(pm)) {
    return;
  }
  if (is_setup(pm)) {
    foul(referee, kicker.side);
  } else if (!world.params.pen_allow_mult_kicks && is_taken(pm) && kicker.side == taker_) {
    foul(referee, taker_);
  } else if (is_ready(pm) || is_taken(pm)) {
    if (is_ready(pm) && kicker.side == taker_ && taken_by(taker_).contains(kicker.unum)) {
      foul(referee, taker_);
    } else if (last_taker_ != nullptr && last_taker_->side == taker_ && last_taker_ != &kicker) {
      foul(referee, taker_);
    } else if (kicker.side != taker_ && !kicker.goalie) {
      foul(referee, rcss::opposite(taker_));
    } else {
      last_taker_ = &kicker;
    }
  }
  const PlayMode now = world.play_mode;
  if (now == PlayMode::PenaltyReadyL || now == PlayMode::PenaltyReadyR) {
    std::set<int>& taken = taken_by(taker_);
    taken.insert(kicker.unum);
    if (taken.size() == 11) taken.clear();
    referee.change_play_mode(now == PlayMode::PenaltyReadyL ? PlayMode::PenaltyTakenL
                                                            : PlayMode::PenaltyTakenR);
  } else if (!is_taken(now)) {
    referee.place_ball(world.ball.pos);  // a kick out of turn does not move the ball
  }
}

void PenaltyRule::on_tackle(Referee& referee, const world::Player& tackler, bool intentional) {
  world::World& world = referee.world();
  const PlayMode pm = world.play_mode;
  if (!modes::is_penalty_shoot_out(pm) || is_result(pm)) {
    return;
  }
  const FoulVerdict verdict = judge_tackle(world, tackler, intentional);
  if (verdict.charge || verdict.yellow || verdict.red) {
    foul(referee, tackler.side == taker_ ? taker_ : rcss::opposite(taker_));
  } else {
    on_kick(referee, tackler);
  }
}

void PenaltyRule::on_catch(Referee& referee, const world::Player& goalie) {
  world::World& world = referee.world();
  const PlayMode pm = world.play_mode;
  if (!modes::is_penalty_shoot_out(pm)) {
    return;
  }
  if (is_taken(pm)) {
    if (goalie.side == taker_) {
      foul(referee, taker_);
    } else if (!pitch_areas::in_penalty_area(goal_, world.ball.pos, world.params.ball_size)) {
      foul(referee, rcss::opposite(taker_));
    } else {
      miss(referee, taker_);
    }
  } else if (is_ready(pm)) {
    foul(referee, goalie.side);
  }
  world.ball_holder.reset();
  world.ball.vel.setZero();
  world.ball.accel.setZero();
}

void PenaltyRule::on_punch(Referee& referee, const world::Player& goalie) {
  on_catch(referee, goalie);
}

void PenaltyRule::score(Referee& referee, rcss::Side side) {
  referee.change_play_mode(modes::for_side(side, PlayMode::PenaltyScoreL, PlayMode::PenaltyScoreR));
  referee.record_penalty(side, true);
  ++kicks_taken_;
  check_score(referee);
}

void PenaltyRule::miss(Referee& referee, rcss::Side side) {
  referee.change_play_mode(modes::for_side(side, PlayMode::PenaltyMissL, PlayMode::PenaltyMissR));
  ++kicks_taken_;
  referee.record_penalty(side, false);
  check_score(referee);
}

void PenaltyRule::foul(Referee& referee, rcss::Side side) {
  referee.announce(side == rcss::Side::Left ? "penalty_foul_l" : "penalty_foul_r");
  if (side == taker_) {
    miss(referee, side);
  } else {
    score(referee, rcss::opposite(side));
  }
}

void PenaltyRule::check_score(Referee& referee) {
  world::World& world = referee.world();
  const rcss::params::ServerParams& p = world.params;
  const int left = world.team(rcss::Side::Left).penalty_scored;
  const int right = world.team(rcss::Side::Right).penalty_scored;
  if (kicks_taken_ > 2 * (p.pen_max_extra_kicks + p.pen_nr_kicks)) {
    if (p.pen_random_winner) {
      const bool left_wins = std::uniform_real_distribution<double>(0.0, 1.0)(world.rng) < 0.5;
      referee.announce(left_wins ? "penalty_winner_l" : "penalty_winner_r");
    } else {
      referee.announce("penalty_draw");
    }
    time_over_ = true;
  } else if (kicks_taken_ > 2 * p.pen_nr_kicks) {
    if (kicks_taken_ % 2 == 0 && left != right) {
      referee.announce(left > right ? "penalty_winner_l" : "penalty_winner_r");
      time_over_ = true;
    }
  } else {
    const int kicks_left = p.pen_nr_kicks - kicks_taken_ / 2;
    int max_left = left + kicks_left;
    int max_right = right + kicks_left;
    if (kicks_taken_ % 2 == 1) {
      --(taker_ == rcss::Side::Left ? max_left : max_right);
    }
    if (max_left < right) {
      referee.announce("penalty_winner_r");
      time_over_ = true;
    } else if (max_right < left) {
      referee.announce("penalty_winner_l");
      time_over_ = true;
    }
  }
}

bool PenaltyRule::players_ready(Referee& referee, rcss::Side side) const {
  const world::World& world = referee.world();
  const PlayMode pm = world.play_mode;
  if (is_result(pm)) {
    return true;
  }
  int outside = 0;
  const world::Player* outside_player = nullptr;
  const world::Player* goalie = nullptr;
  for (const world::Player& p : world.players) {
    if (!p.in_play() || p.side != side) continue;
    if (p.goalie) {
      goalie = &p;
      continue;
    }
    if (p.pos.norm() > world::kCentreCircleRadius - world.type_of(p).player_size) {
      ++outside;
      outside_player = &p;
    }
  }
  if (goalie == nullptr) {
    return false;
  }
  bool ok = true;
  if (side == taker_) {
    if (outside == 0) {
      if (is_setup(pm) && (goalie->pos - world.ball.pos).norm() <= 2.0) {
        outside_player = goalie;
      }
    } else if (std::fabs(goalie->pos.x()) < world::kPitchHalfLength - 1.5 ||
               std::fabs(goalie->pos.y()) < world::kPenaltyAreaHalfWidth - 1.5) {
      ok = false;
    } else if (outside > 1) {
      ok = false;
    } else if (is_setup(pm) && outside_player != nullptr &&
               (outside_player->pos - world.ball.pos).norm() > 2.0) {
      ok = false;
    }
  } else {
    if (!is_taken(pm) &&
        (std::fabs(goalie->pos.x()) < world::kPitchHalfLength - world.params.pen_max_goalie_dist_x ||
         std::fabs(goalie->pos.y()) > world.params.goal_width * 0.5)) {
      ok = false;
    }
    if (outside != 0) {
      ok = false;
    }
  }
  if (ok && outside_player != nullptr && is_setup(pm) && side == taker_ &&
      taken_by(side).contains(outside_player->unum)) {
    ok = false;
  }
  return ok;
}

const world::Player* PenaltyRule::candidate_taker(const Referee& referee) const {
  const world::World& world = referee.world();
  const std::set<int>& taken = taken_by(taker_);
  const world::Player* candidate = nullptr;
  const world::Player* goalie = nullptr;
  double best = std::numeric_limits<double>::max();
  for (const world::Player& p : world.players) {
    if (!p.in_play() || p.side != taker_ || taken.contains(p.unum)) continue;
    if (p.goalie) {
      goalie = &p;
      continue;
    }
    const double d2 = (p.pos - world.ball.pos).squaredNorm();
    if (d2 < best) {
      best = d2;
      candidate = &p;
    }
  }
  return candidate != nullptr ? candidate : goalie;
}

void PenaltyRule::place_players(Referee& referee, rcss::Side side) {
  world::World& world = referee.world();
  const bool taken = is_taken(world.play_mode);
  const double s = rcss::sign(goal_);
  if (side == taker_) {
    const world::Player* taker = last_taker_ != nullptr ? last_taker_ : candidate_taker(referee);
    for (world::Player& p : world.players) {
      if (!p.in_play() || p.side != side) continue;
      if (&p == taker) {
        if (!taken) keep_within(p, world.ball.pos, 2.0);
      } else if (p.goalie) {
        const Eigen::Vector2d wait(-s * (world::kPitchHalfLength + 2.0), p.pos.y() > 0.0 ? 25.0 : -25.0);
        keep_within(p, wait, 2.0);
      } else {
        keep_within(p, Eigen::Vector2d::Zero(),
                    world::kCentreCircleRadius - world.type_of(p).player_size);
      }
    }
    return;
  }
  const double goalie_line = -s * (world::kPitchHalfLength - world.params.pen_max_goalie_dist_x);
  for (world::Player& p : world.players) {
    if (!p.in_play() || p.side != side) continue;
    if (p.goalie) {
      if (!taken && (p.pos.x() - goalie_line) * s > 0.0) {
        p.pos = {goalie_line - 1.5 * s, 0.0};
      }
    } else {
      keep_within(p, Eigen::Vector2d::Zero(),
                  world::kCentreCircleRadius - world.type_of(p).player_size);
    }
  }
}

void PenaltyRule::on_play_mode_change(Referee& referee, PlayMode mode) {
  if (!modes::is_penalty_shoot_out(referee.world().play_mode)) {
    return;
  }
  const rcss::params::ServerParams& p = referee.world().params;
  if (is_setup(mode)) {
    last_taker_ = nullptr;
    timer_ = p.pen_setup_wait;
  } else if (is_ready(mode)) {
    last_taker_ = nullptr;
    timer_ = p.pen_ready_wait;
  } else if (is_taken(mode)) {
    timer_ = p.pen_taken_wait;
  } else if (is_result(mode)) {
    last_taker_ = nullptr;
    timer_ = p.pen_before_setup_wait;
  } else {
    last_taker_ = nullptr;
  }
}

}  // namespace hamr::sim::referee::rules
