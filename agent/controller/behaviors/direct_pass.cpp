#include "agent/controller/behaviors/direct_pass.hpp"

namespace hamr::agent::controller::behaviors {

std::vector<Eigen::Vector2d> DirectPass::receive_points(const State& /*state*/,
                                                        const Eigen::Vector2d& mate) const {
  return {mate};
}

}  // namespace hamr::agent::controller::behaviors
