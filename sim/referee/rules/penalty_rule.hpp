#pragma once

#include <set>

#include <Eigen/Core>

#include "rcss/play_mode.hpp"
#include "rcss/side.hpp"
#include "sim/referee/rule.hpp"

namespace hamr::sim::referee::rules {

// The penalty shoot-out (§4.6, rcssserver PenaltyRef): starts when the last
// half ends tied and penalty_shoot_outs is on. A random goal
// (penalty_onfield_x) and first taker; each kick runs penalty_setup_x →
// penalty_ready_x → penalty_taken_x → penalty_score_x / penalty_miss_x with
// the pen_*_wait timers; players are checked (non-takers in the centre
// circle, the defending goalie near its line) and, with
// pen_coach_moves_players, placed by the referee. Fouls count as a miss for
// the taking side and as a goal for the defenders. pen_nr_kicks each, then
// sudden death up to pen_max_extra_kicks; penalty_winner_x or penalty_draw,
// then time_over.
class PenaltyRule final : public Rule {
 public:
  void on_kick(Referee& referee, const world::Player& kicker) override;
  void on_tackle(Referee& referee, const world::Player& tackler, bool foul) override;
  void on_catch(Referee& referee, const world::Player& goalie) override;
  void on_punch(Referee& referee, const world::Player& goalie) override;
  void analyse(Referee& referee) override;
  void on_play_mode_change(Referee& referee, rcss::PlayMode mode) override;

 private:
  void start(Referee& referee);
  void next_kick(Referee& referee);
  void handle_timeout(Referee& referee, bool left_ok, bool right_ok);
  void handle_timer(Referee& referee, bool left_ok, bool right_ok);
  void score(Referee& referee, rcss::Side side);
  void miss(Referee& referee, rcss::Side side);
  void foul(Referee& referee, rcss::Side side);
  void check_score(Referee& referee);
  bool players_ready(Referee& referee, rcss::Side side) const;
  void place_players(Referee& referee, rcss::Side side);
  const world::Player* candidate_taker(const Referee& referee) const;
  std::set<int>& taken_by(rcss::Side side);
  const std::set<int>& taken_by(rcss::Side side) const;

  bool started_ = false;
  bool time_over_ = false;
  rcss::Side goal_ = rcss::Side::Left;   // the goal the kicks are taken at
  rcss::Side taker_ = rcss::Side::Left;  // the side taking the current kick
  int timer_ = -1;
  int kicks_taken_ = 0;
  const world::Player* last_taker_ = nullptr;
  Eigen::Vector2d prev_ball_ = Eigen::Vector2d::Zero();
  std::set<int> left_taken_;
  std::set<int> right_taken_;
};

}  // namespace hamr::sim::referee::rules
