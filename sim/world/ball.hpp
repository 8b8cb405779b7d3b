#pragma once

#include <Eigen/Core>

namespace hamr::sim::world {

// The ball: global, unmirrored position and velocity (m, m/cycle) and the
// acceleration accumulated from kicks and tackles since the last step.
struct Ball {
  Eigen::Vector2d pos = Eigen::Vector2d::Zero();
  Eigen::Vector2d vel = Eigen::Vector2d::Zero();
  Eigen::Vector2d accel = Eigen::Vector2d::Zero();
};

}  // namespace hamr::sim::world
