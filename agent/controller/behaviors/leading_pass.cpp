#include "agent/controller/behaviors/leading_pass.hpp"

namespace hamr::agent::controller::behaviors {

std::optional<Eigen::Vector2d> LeadingPass::receive_point(const State& /*state*/,
                                                          const Eigen::Vector2d& mate) const {
  return Eigen::Vector2d(mate.x() + lead_, mate.y());
}

}  // namespace hamr::agent::controller::behaviors
