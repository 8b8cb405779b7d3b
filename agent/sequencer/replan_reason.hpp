#pragma once

#include <string_view>

namespace hamr::agent::sequencer {

// Why the Sequencer alerts the Deliberator (DESIGN.md, Sequencer row).
enum class ReplanReason {
  NoPlay,           // nothing to run yet
  PlayDone,         // the play reached its end (Play::update_done)
  PlayTypeChanged,  // the situation no longer fits the play type
  DeadlinePassed,   // the play outlived its deadline
  Stuck,            // the same movement won for long without getting anywhere
  Looping,          // two body behaviors took turns for many cycles
  CoordinatorAlert, // the Coordinator saw an appreciable change (Deliberator::alert)
};

// "no_play", "play_done", "play_type_changed", "deadline_passed", "stuck",
// "looping", "coordinator_alert" (the `replan` telemetry event's reason).
std::string_view to_string(ReplanReason reason);

}  // namespace hamr::agent::sequencer
