#pragma once

#include "agent/controller/behavior.hpp"

namespace hamr::agent::controller {

// Base class of the concrete behaviors (GoTo, KickTo, Mark, …): a behavior
// with no candidates of its own. Subclasses implement do_gen_action() and
// compute their own utility from the State. Same ownership and threading
// rules as Behavior.
class Leaf : public Behavior {
 public:
  using Behavior::Behavior;

  [[nodiscard]] std::span<Behavior* const> children() const final { return {}; }
};

}  // namespace hamr::agent::controller
