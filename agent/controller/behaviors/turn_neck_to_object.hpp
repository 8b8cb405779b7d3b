#pragma once

#include "agent/controller/behaviors/soccer_behavior.hpp"

namespace hamr::agent::controller::behaviors {

// TurnNeckToObject: keeps the head on an object (the ball unless a point is
// set) on the neck channel, so it fuses with any body behavior: the neck
// angle that looks at it, limited to [minneckang, maxneckang], reached with
// one turn_neck limited to [minneckmoment, maxneckmoment]. Utility 0.5;
// declines when the head is already within 1° or the ball is unknown.
class TurnNeckToObject : public SoccerBehavior {
 public:
  using SoccerBehavior::SoccerBehavior;

  void set_point(const Eigen::Vector2d& point) { point_ = point; }
  void track_ball() { point_.reset(); }

  // The turn_neck that looks at the object once the body has turned by
  // `body_turn_deg` this cycle (the head turns with the body, so a neck
  // aimed against the body as it is would look that far beside it);
  // nothing when the object is unknown or the head will be within 1° of it.
  [[nodiscard]] std::optional<rcss::commands::TurnNeck> neck_command(const State& state,
                                                                     double body_turn_deg) const;

 protected:
  Vote do_gen_action(const State& state) override;

 private:
  std::optional<Eigen::Vector2d> point_;
};

}  // namespace hamr::agent::controller::behaviors
