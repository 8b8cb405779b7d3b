#pragma once

#include "agent/controller/state.hpp"
#include "agent/controller/vote.hpp"

#include <span>
#include <string>

namespace hamr::agent::controller {

// The outcome of a behavior's last gen_action().
enum class Status {
  // Never run.
  Idle,
  // Proposed a non-empty action with a positive utility.
  Proposed,
  // Had nothing useful to do (empty action or utility <= 0).
  Declined,
};

// "idle", "proposed" or "declined".
std::string_view to_string(Status status);

// A node of the Unified Behavior Framework: anything that turns the State
// into a proposed Action with a utility. Leaves are concrete behaviors;
// Composites arbitrate between candidate behaviors.
//
// gen_action() is the non-virtual entry point: it calls the protected
// do_gen_action(), normalises the answer (a NaN, negative or zero utility, or
// an empty action, becomes the empty vote) and records status, utility and
// cycle for inspection. Behaviors are owned by a BehaviorSet and referenced
// by pointer from composites, so they are neither copyable nor movable.
// Not thread-safe: a behavior tree runs on the agent's decision thread.
class Behavior {
 public:
  explicit Behavior(std::string name);
  virtual ~Behavior() = default;
  Behavior(const Behavior&) = delete;
  Behavior& operator=(const Behavior&) = delete;
  Behavior(Behavior&&) = delete;
  Behavior& operator=(Behavior&&) = delete;

  // Runs the behavior for `state.cycle`. Returns the normalised vote: either
  // a non-empty action with utility > 0 (status Proposed) or the empty vote
  // (status Declined).
  Vote gen_action(const State& state);

  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] Status last_status() const { return last_status_; }
  // The utility of the last (normalised) vote; 0 when idle or declined.
  [[nodiscard]] double last_utility() const { return last_utility_; }
  // The cycle of the last run; -1 when idle.
  [[nodiscard]] int last_cycle() const { return last_cycle_; }

  // The candidate behaviors below this one (none for a leaf).
  [[nodiscard]] virtual std::span<Behavior* const> children() const { return {}; }
  // How the node names itself in BehaviorSet::describe(); the name by default.
  [[nodiscard]] virtual std::string label() const { return name_; }

 protected:
  // The behavior proper: examine `state`, return the action and its utility.
  virtual Vote do_gen_action(const State& state) = 0;

 private:
  std::string name_;
  Status last_status_ = Status::Idle;
  double last_utility_ = 0.0;
  int last_cycle_ = -1;
};

}  // namespace hamr::agent::controller
