#include "agent/controller/behaviors/leading_pass.hpp"

#include "agent/controller/behaviors/situation.hpp"
#include "rcss/geometry/angles.hpp"

#include <cmath>

namespace hamr::agent::controller::behaviors {

namespace {

// A lead towards their goal that is within this angle of straight ahead is
// the straight one again.
constexpr double kSameLeadDeg = 20.0;

}  // namespace

std::vector<Eigen::Vector2d> LeadingPass::receive_points(const State& /*state*/,
                                                         const Eigen::Vector2d& mate) const {
  namespace geo = rcss::geometry;
  std::vector<Eigen::Vector2d> points = {Eigen::Vector2d(mate.x() + lead_, mate.y()),
                                         Eigen::Vector2d(mate.x() + 2.0 * lead_, mate.y())};
  const Eigen::Vector2d to_goal = their_goal() - mate;
  if (to_goal.norm() > 2.0 * lead_ &&
      std::fabs(geo::rad_to_deg(geo::angle_of(to_goal))) > kSameLeadDeg) {
    points.emplace_back(mate + to_goal.normalized() * 2.0 * lead_);
  }
  return points;
}

}  // namespace hamr::agent::controller::behaviors
