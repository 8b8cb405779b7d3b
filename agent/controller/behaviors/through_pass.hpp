#pragma once

#include "agent/controller/behaviors/pass.hpp"

namespace hamr::agent::controller::behaviors {

// ThroughPass: plays the ball through the defence into the space behind the
// offside line, for a team-mate within 10 m of that line: to 5 m past the
// line (at least 6 m ahead of him, at most 3 m from the goal line), arriving
// slowly (end speed 0.5) so he runs onto it. Base utility 0.25; rating as
// Pass.
class ThroughPass final : public Pass {
 public:
  ThroughPass(std::string name, const BodyModel& model) : Pass(std::move(name), model, 0.25, 0.5) {}

 protected:
  [[nodiscard]] std::vector<Eigen::Vector2d> receive_points(
      const State& state, const Eigen::Vector2d& mate) const override;
};

}  // namespace hamr::agent::controller::behaviors
