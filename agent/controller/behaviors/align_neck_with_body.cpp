#include "agent/controller/behaviors/align_neck_with_body.hpp"

#include <algorithm>
#include <cmath>

namespace hamr::agent::controller::behaviors {

Vote AlignNeckWithBody::do_gen_action(const State& state) {
  if (std::fabs(state.self_neck_deg) < 1.0) {
    return {};
  }
  const auto& server = model().server();
  Vote vote;
  vote.action.neck = rcss::commands::TurnNeck{
      std::clamp(-state.self_neck_deg, server.minneckmoment, server.maxneckmoment)};
  vote.utility = 0.1;
  return vote;
}

}  // namespace hamr::agent::controller::behaviors
