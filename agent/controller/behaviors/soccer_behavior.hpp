#pragma once

#include "agent/controller/behaviors/body_model.hpp"
#include "agent/controller/leaf.hpp"

#include <string>
#include <utility>

namespace hamr::agent::controller::behaviors {

// Base of the soccer behaviors (thesis §4.2.1.1): a Leaf that reads the
// robot's physics from a BodyModel. The model is not owned; the agent keeps
// one per robot alive for as long as its behaviors exist. Same threading
// rules as Behavior.
class SoccerBehavior : public Leaf {
 public:
  SoccerBehavior(std::string name, const BodyModel& model) : Leaf(std::move(name)), model_(&model) {}

  [[nodiscard]] const BodyModel& model() const { return *model_; }

 private:
  const BodyModel* model_;
};

// A vote proposing `command` on the body channel with `utility`.
inline Vote body_vote(BodyCommand command, double utility) {
  Vote vote;
  vote.action.body = std::move(command);
  vote.utility = utility;
  return vote;
}

}  // namespace hamr::agent::controller::behaviors
