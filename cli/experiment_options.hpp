#pragma once

#include <string>

namespace hamr::cli {

// What an `experiment` command's answer is (View::Experiment), and whether
// `experiment run` follows the experiment to its end (--wait).
struct ExperimentOptions {
  enum class Action {
    Created,
    List,
    Details,
    Stopping,
    // `report --format table`: the statistics beside the thesis' figures.
    Report,
    // `import BUNDLE...`: what each bundle brought.
    Imported,
    // `plans`: the ready-made plans.
    Plans,
  };
  Action action = Action::Details;
  bool wait = false;
  // `run --plan-file FILE`: the plan document to send, read (and put into
  // the request's body as `plan`) just before the call; empty for --plan.
  std::string plan_file;
};

}  // namespace hamr::cli
