#pragma once

namespace hamr::agent::coordinator {

// The thesis' task utility (eq. 3.1): fitness − cost when fitness exceeds
// cost, 0 otherwise (the robot cannot do the task profitably). Pure.
[[nodiscard]] double task_utility(double fitness, double cost);

}  // namespace hamr::agent::coordinator
