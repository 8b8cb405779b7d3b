#include "agent/controller/behaviors/direct_pass.hpp"

namespace hamr::agent::controller::behaviors {

std::optional<Eigen::Vector2d> DirectPass::receive_point(const State& /*state*/,
                                                         const Eigen::Vector2d& mate) const {
  return mate;
}

}  // namespace hamr::agent::controller::behaviors
