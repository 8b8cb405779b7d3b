#include "agent/controller/behaviors/through_pass.hpp"

#include "agent/controller/behaviors/situation.hpp"
#include "rcss/geometry/field.hpp"

#include <algorithm>

namespace hamr::agent::controller::behaviors {

std::vector<Eigen::Vector2d> ThroughPass::receive_points(const State& state,
                                                         const Eigen::Vector2d& mate) const {
  const double line = offside_line(state);
  if (line - mate.x() > 10.0) {
    return {};
  }
  const double x =
      std::min(std::max(line + 5.0, mate.x() + 6.0), rcss::geometry::kPitchHalfLength - 3.0);
  return {Eigen::Vector2d(x, mate.y())};
}

}  // namespace hamr::agent::controller::behaviors
