#pragma once

#include "agent/controller/behaviors/soccer_behavior.hpp"

namespace hamr::agent::controller::behaviors {

// KickBallCloseToBody: a short kick that puts the ball, next cycle, at
// `angle` degrees off the body and `fraction` of the kickable area from
// where we will be (position + velocity), so it stays under control.
// Utility 0.15 (a fallback that keeps possession); declines when the ball
// is not kickable or already within 0.1 m of that spot.
class KickBallCloseToBody : public SoccerBehavior {
 public:
  KickBallCloseToBody(std::string name, const BodyModel& model, double angle = 0.0,
                      double fraction = 0.6);

  void set_angle(double angle) { angle_ = angle; }
  // The spot next cycle, in the team frame.
  [[nodiscard]] Eigen::Vector2d spot(const State& state) const;

 protected:
  Vote do_gen_action(const State& state) override;

 private:
  double angle_;
  double fraction_;
};

}  // namespace hamr::agent::controller::behaviors
