#include "agent/controller/composite.hpp"

#include <algorithm>
#include <utility>

namespace hamr::agent::controller {

namespace {

// True when `target` is `node` or lies anywhere below it.
bool reaches(const Behavior& node, const Behavior& target) {
  if (&node == &target) {
    return true;
  }
  const auto children = node.children();
  return std::any_of(children.begin(), children.end(),
                     [&target](const Behavior* child) { return reaches(*child, target); });
}

}  // namespace

std::string_view to_string(AddError error) {
  switch (error) {
    case AddError::Cycle:
      return "cycle";
    case AddError::Duplicate:
      return "duplicate";
  }
  return "cycle";
}

Composite::Composite(std::string name, std::unique_ptr<Arbiter> arbiter)
    : Behavior(std::move(name)), arbiter_(std::move(arbiter)) {}

tl::expected<void, AddError> Composite::add(Behavior& candidate, double weight, int priority) {
  if (std::find(children_.begin(), children_.end(), &candidate) != children_.end()) {
    return tl::make_unexpected(AddError::Duplicate);
  }
  if (reaches(candidate, *this)) {
    return tl::make_unexpected(AddError::Cycle);
  }
  candidates_.push_back(Candidate{&candidate, weight, priority});
  children_.push_back(&candidate);
  return {};
}

void Composite::clear() {
  candidates_.clear();
  children_.clear();
}

std::string Composite::label() const {
  std::string out = name();
  out += '<';
  out += arbiter_->name();
  out += '>';
  return out;
}

Vote Composite::do_gen_action(const State& state) {
  ballots_.clear();
  for (std::size_t i = 0; i < candidates_.size(); ++i) {
    const Candidate& candidate = candidates_[i];
    // Every candidate runs, so each records its own status this cycle.
    Vote vote = candidate.behavior->gen_action(state);
    const double utility = candidate.weight * vote.utility;
    if (!vote.action.empty() && utility > 0.0) {
      ballots_.push_back(Ballot{candidate.behavior, std::move(vote), utility, candidate.priority, i});
    }
  }
  last_arbitration_ = arbiter_->arbitrate(ballots_);
  return last_arbitration_.vote;
}

}  // namespace hamr::agent::controller
