#pragma once

#include "agent/controller/behaviors/soccer_behavior.hpp"

namespace hamr::agent::controller::behaviors {

// Mark: man-to-man defence of the opponent the Coordinator assigned: stands
// `distance` metres from him on the line to our goal. Utility 0.6 (0.7 when
// he is within 20 m of the ball, a threat: then at full power, else at no
// more than 60 and BodyModel::sustainable_power); declines without an
// assignment, when he is unknown, or when already within 1 m of the
// marking spot.
class Mark : public SoccerBehavior {
 public:
  Mark(std::string name, const BodyModel& model, double distance = 2.0);

  // The opponent to mark (0 = none).
  void set_opponent(int unum) { opponent_ = unum; }
  [[nodiscard]] int opponent() const { return opponent_; }
  // The marking spot for the opponent at `opponent`.
  [[nodiscard]] Eigen::Vector2d spot(const Eigen::Vector2d& opponent) const;

 protected:
  Vote do_gen_action(const State& state) override;

 private:
  double distance_;
  int opponent_ = 0;
};

}  // namespace hamr::agent::controller::behaviors
