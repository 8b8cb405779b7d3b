#pragma once

#include "agent/controller/leaf.hpp"

#include <utility>

namespace hamr::agent::controller::testing {

// A leaf that proposes whatever vote the test sets, and counts its runs.
class FixedLeaf final : public Leaf {
 public:
  FixedLeaf(std::string name, Action action, double utility)
      : Leaf(std::move(name)), vote_{std::move(action), utility} {}

  void set(Action action, double utility) { vote_ = Vote{std::move(action), utility}; }
  void set_utility(double utility) { vote_.utility = utility; }
  [[nodiscard]] int runs() const { return runs_; }

 protected:
  Vote do_gen_action(const State& /*state*/) override {
    ++runs_;
    return vote_;
  }

 private:
  Vote vote_;
  int runs_ = 0;
};

// A state that is only its cycle number.
inline State at_cycle(int cycle) {
  State state;
  state.cycle = cycle;
  return state;
}

inline Action body(BodyCommand command) {
  Action action;
  action.body = std::move(command);
  return action;
}

inline Action neck(double angle) {
  Action action;
  action.neck = rcss::commands::TurnNeck{angle};
  return action;
}

inline Action view(rcss::commands::ViewWidth width) {
  Action action;
  action.view = rcss::commands::ChangeView{width, rcss::commands::ViewQuality::High};
  return action;
}

}  // namespace hamr::agent::controller::testing
