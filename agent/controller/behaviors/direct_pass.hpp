#pragma once

#include "agent/controller/behaviors/pass.hpp"

namespace hamr::agent::controller::behaviors {

// DirectPass: passes to a team-mate's feet (base utility 0.3, end speed
// 1.0 so the receiver can stop it). Rating as Pass.
class DirectPass final : public Pass {
 public:
  DirectPass(std::string name, const BodyModel& model) : Pass(std::move(name), model, 0.3, 1.0) {}

 protected:
  [[nodiscard]] std::vector<Eigen::Vector2d> receive_points(
      const State& state, const Eigen::Vector2d& mate) const override;
};

}  // namespace hamr::agent::controller::behaviors
