#include "agent/controller/behaviors/search_ball.hpp"

#include "agent/controller/behaviors/situation.hpp"

#include <algorithm>
#include <utility>

namespace hamr::agent::controller::behaviors {

namespace {

// Consecutive sees of the sweep overlap by this share of the cone, so a
// ball on the edge between two is in one of them (39.6° a cycle; 0.1 made
// it 40.5°, whose half degrees put the mirrored world's directions on
// rounding ties: SideMirrorTest saw the two sides localise apart).
constexpr double kSweepOverlap = 0.12;

}  // namespace

SearchBall::SearchBall(std::string name, const BodyModel& model, int stale_cycles)
    : SoccerBehavior(std::move(name), model), stale_cycles_(stale_cycles) {}

double SearchBall::sweep_step_deg() const {
  return model().server().visible_angle * 0.5 * (1.0 - kSweepOverlap);
}

Vote SearchBall::do_gen_action(const State& state) {
  double utility = 1.0;
  if (state.ball.known()) {
    const int age = state.cycle - state.ball.seen_cycle;
    if (age < stale_cycles_) {
      return {};
    }
    utility = std::max(0.3, 0.9 * ramp(age, stale_cycles_, 3.0 * stale_cycles_));
  }
  return body_vote(rcss::commands::Turn{model().turn_moment(state, sweep_step_deg())}, utility);
}

}  // namespace hamr::agent::controller::behaviors
