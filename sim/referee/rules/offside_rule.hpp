#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "rcss/play_mode.hpp"
#include "rcss/side.hpp"
#include "sim/referee/rule.hpp"

namespace hamr::sim::referee::rules {

// Offside (§4.4, rcssserver OffsideRef): every kick, tackle or touch records
// the teammates beyond the offside line; a candidate who then plays the ball,
// or attempts to within offside_active_area_size, is offside: 30 cycles of
// offside_x (offenders kept back, cleared in the last 5), then free_kick for
// the other side at the offside position.
class OffsideRule final : public Rule {
 public:
  void on_kick(Referee& referee, const world::Player& kicker) override;
  void on_failed_kick(Referee& referee, const world::Player& kicker) override;
  void on_tackle(Referee& referee, const world::Player& tackler, bool foul) override;
  void on_failed_tackle(Referee& referee, const world::Player& tackler, bool foul) override;
  void on_touch(Referee& referee, const world::Player& player) override;
  void analyse(Referee& referee) override;
  void on_play_mode_change(Referee& referee, rcss::PlayMode mode) override;

 private:
  struct Candidate {
    const world::Player* player;
    Eigen::Vector2d pos;  // (offside line x, player y) at the time of the pass
  };
  void mark(Referee& referee, const world::Player& kicker, double accel);
  void check_attempt(Referee& referee, const world::Player& kicker);
  void call_offside(Referee& referee);
  void keep_offenders_back(Referee& referee);

  std::vector<Candidate> candidates_;
  std::optional<rcss::Side> last_kicker_side_;
  int last_kick_time_ = -1;
  int last_kick_stoppage_ = -1;
  double last_kick_accel_ = 0.0;
  Eigen::Vector2d offside_pos_ = Eigen::Vector2d::Zero();
  int after_offside_ = 0;
};

}  // namespace hamr::sim::referee::rules
