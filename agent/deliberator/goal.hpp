#pragma once

#include "agent/coordinator/task.hpp"

#include <vector>

namespace hamr::agent::deliberator {

// One piece of an injected goal: a task with the goal's priority and
// deadline, and who does it. `owner` is the team-mate whose role the task
// fits (he executes it without an auction); 0 means the task needs more than
// one robot and goes to the Coordinator as a request for help.
struct SubTask {
  coordinator::Task task;
  int owner = 0;
};

// A team goal as the Deliberator keeps it: the injected task (kind
// Formation or Play) and the cycle it arrived, so its deadline can be
// checked. A plain value.
struct Goal {
  coordinator::Task task;
  int received_cycle = 0;

  // True while the goal's deadline has not passed at `cycle` (always true
  // without a deadline).
  [[nodiscard]] bool active(int cycle) const {
    return task.deadline_cycles <= 0 || cycle - received_cycle <= task.deadline_cycles;
  }
};

}  // namespace hamr::agent::deliberator
