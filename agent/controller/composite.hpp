#pragma once

#include "agent/controller/arbiter.hpp"
#include "agent/controller/behavior.hpp"

#include <tl/expected.hpp>

#include <memory>
#include <vector>

namespace hamr::agent::controller {

// Why Composite::add refused a candidate.
enum class AddError {
  // The candidate is the composite itself or contains it: running it would
  // recurse forever.
  Cycle,
  // The candidate is already in this composite.
  Duplicate,
};

// "cycle" or "duplicate".
std::string_view to_string(AddError error);

// A candidate as added to a Composite: a non-owning pointer plus the weight
// that scales its utility and the priority that ranks it for the Priority
// and CommandFusion arbiters.
struct Candidate {
  Behavior* behavior = nullptr;
  double weight = 1.0;
  int priority = 0;
};

// A behavior made of candidate behaviors and an Arbiter strategy: each
// cycle it runs every candidate (in insertion order), hands the proposing
// ones to the arbiter and proposes the arbiter's merged action. Composites
// nest. The Sequencer fills and clears the candidate list as plays change.
//
// Owns its arbiter; does not own its candidates (a BehaviorSet does; they
// must outlive their use here). Not thread-safe.
class Composite final : public Behavior {
 public:
  // `arbiter` must not be null.
  Composite(std::string name, std::unique_ptr<Arbiter> arbiter);

  // Adds `candidate` with `weight` (its utility is multiplied by it; <= 0
  // disables it) and `priority` (higher ranks first). Fails, changing
  // nothing, if the candidate is already here or would make a cycle.
  [[nodiscard]] tl::expected<void, AddError> add(Behavior& candidate, double weight = 1.0,
                                                 int priority = 0);
  // Removes every candidate.
  void clear();

  [[nodiscard]] const std::vector<Candidate>& candidates() const { return candidates_; }
  [[nodiscard]] const Arbiter& arbiter() const { return *arbiter_; }
  // The decision of the last run (which candidate supplied each channel).
  [[nodiscard]] const Arbitration& last_arbitration() const { return last_arbitration_; }

  [[nodiscard]] std::span<Behavior* const> children() const override { return children_; }
  // "name<ArbiterName>".
  [[nodiscard]] std::string label() const override;

 protected:
  Vote do_gen_action(const State& state) override;

 private:
  std::unique_ptr<Arbiter> arbiter_;
  std::vector<Candidate> candidates_;
  // The same pointers as candidates_, for children().
  std::vector<Behavior*> children_;
  std::vector<Ballot> ballots_;
  Arbitration last_arbitration_;
};

}  // namespace hamr::agent::controller
