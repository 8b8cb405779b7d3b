#include "agent/coordinator/marking.hpp"

#include "agent/coordinator/utility.hpp"

#include <algorithm>
#include <cstddef>

namespace hamr::agent::coordinator {

double Marking::utility(const world::PlayerEstimate& self, double stamina_max,
                        const Eigen::Vector2d& target) const {
  const double fitness = self.type * params_.fitness_per_type;
  const double stamina_used = std::max(0.0, stamina_max - self.stamina) * params_.stamina_cost_per_unit;
  const double cost = (target - self.position).norm() + stamina_used;
  return task_utility(fitness, cost);
}

std::optional<MarkChoice> Marking::choose(const world::PlayerEstimate& self, double stamina_max,
                                          std::span<const MarkCandidate> candidates,
                                          std::span<const int> marked) const {
  const auto is_marked = [marked](int opponent) {
    return std::find(marked.begin(), marked.end(), opponent) != marked.end();
  };
  // Strictly greater keeps the earlier candidate on ties.
  std::optional<MarkChoice> best_free;
  std::optional<MarkChoice> best_any;
  for (const MarkCandidate& candidate : candidates) {
    const double u = utility(self, stamina_max, candidate.position);
    if (!best_any || u > best_any->utility) {
      best_any = MarkChoice{candidate.opponent, u, true};
    }
    if (!is_marked(candidate.opponent) && (!best_free || u > best_free->utility)) {
      best_free = MarkChoice{candidate.opponent, u, false};
    }
  }
  return best_free ? best_free : best_any;
}

bool Marking::yields(int self_unum, int target, int utility, std::span<const UtilityMessage> claims) {
  return std::any_of(claims.begin(), claims.end(), [&](const UtilityMessage& claim) {
    return claim.unum != self_unum && claim.target == target &&
           (claim.utility > utility || (claim.utility == utility && claim.unum < self_unum));
  });
}

std::vector<MarkCandidate> Marking::candidates(const world::WorldState& world, int max_age) {
  const Eigen::Vector2d our_goal(-52.5, 0.0);
  std::vector<MarkCandidate> out;
  for (std::size_t i = 0; i < world.opponents.size(); ++i) {
    const world::PlayerEstimate& opponent = world.opponents[i];
    if (opponent.known() && world.cycle - opponent.seen_cycle <= max_age && opponent.position.x() < 0.0) {
      out.push_back(MarkCandidate{static_cast<int>(i) + 1, opponent.position});
    }
  }
  std::stable_sort(out.begin(), out.end(), [&our_goal](const MarkCandidate& a, const MarkCandidate& b) {
    return (a.position - our_goal).norm() < (b.position - our_goal).norm();
  });
  return out;
}

}  // namespace hamr::agent::coordinator
