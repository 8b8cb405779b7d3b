#include "agent/controller/behaviors/move_to_pos_along_line.hpp"

namespace hamr::agent::controller::behaviors {

namespace {

constexpr double kAlongLineUtility = 0.4;
constexpr double kAlongLineTolerance = 1.0;

}  // namespace

void MoveToPosAlongLine::set_line(const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                                  double distance) {
  const Eigen::Vector2d line = to - from;
  const double length = line.norm();
  point_ = length <= distance ? to : Eigen::Vector2d(from + line / length * distance);
}

Vote MoveToPosAlongLine::do_gen_action(const State& state) {
  if (!point_) {
    return {};
  }
  const auto command =
      model().go_to(state, *point_, kAlongLineTolerance, model().server().max_dash_power);
  if (!command) {
    return {};
  }
  return body_vote(*command, kAlongLineUtility);
}

}  // namespace hamr::agent::controller::behaviors
