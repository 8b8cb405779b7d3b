#pragma once

#include "agent/controller/behaviors/pass.hpp"

namespace hamr::agent::controller::behaviors {

// LeadingPass: passes `lead` metres ahead of a team-mate (towards the
// opponents' goal) so he takes it running (base utility 0.28, end speed
// 0.8). Rating as Pass.
class LeadingPass final : public Pass {
 public:
  LeadingPass(std::string name, const BodyModel& model, double lead = 3.0)
      : Pass(std::move(name), model, 0.28, 0.8), lead_(lead) {}

 protected:
  [[nodiscard]] std::optional<Eigen::Vector2d> receive_point(
      const State& state, const Eigen::Vector2d& mate) const override;

 private:
  double lead_;
};

}  // namespace hamr::agent::controller::behaviors
