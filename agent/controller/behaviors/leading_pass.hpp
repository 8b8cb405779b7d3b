#pragma once

#include "agent/controller/behaviors/pass.hpp"

namespace hamr::agent::controller::behaviors {

// LeadingPass: passes ahead of a team-mate so he takes it running: `lead`
// and twice `lead` metres straight ahead (towards the opponents' goal line),
// and twice `lead` towards their goal's centre when that is more than 20°
// off straight ahead (base utility 0.28, end speed 0.8 or faster, Pass).
// Rating as Pass.
class LeadingPass final : public Pass {
 public:
  LeadingPass(std::string name, const BodyModel& model, double lead = 3.0)
      : Pass(std::move(name), model, 0.28, 0.8), lead_(lead) {}

 protected:
  [[nodiscard]] std::vector<Eigen::Vector2d> receive_points(
      const State& state, const Eigen::Vector2d& mate) const override;

 private:
  double lead_;
};

}  // namespace hamr::agent::controller::behaviors
