#include "agent/controller/behaviors/search_ball.hpp"

#include "agent/controller/behaviors/situation.hpp"

#include <algorithm>
#include <utility>

namespace hamr::agent::controller::behaviors {

SearchBall::SearchBall(std::string name, const BodyModel& model, int stale_cycles)
    : SoccerBehavior(std::move(name), model), stale_cycles_(stale_cycles) {}

Vote SearchBall::do_gen_action(const State& state) {
  double utility = 1.0;
  if (state.ball.known()) {
    const int age = state.cycle - state.ball.seen_cycle;
    if (age < stale_cycles_) {
      return {};
    }
    utility = std::max(0.3, 0.9 * ramp(age, stale_cycles_, 3.0 * stale_cycles_));
  }
  return body_vote(rcss::commands::Turn{model().turn_moment(state, model().server().visible_angle)},
                   utility);
}

}  // namespace hamr::agent::controller::behaviors
