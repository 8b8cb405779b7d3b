#pragma once

#include "agent/coordinator/messages.hpp"
#include "agent/world/world_state.hpp"

#include <Eigen/Core>

#include <optional>
#include <span>
#include <vector>

namespace hamr::agent::coordinator {

// The constants of the marking utility.
struct MarkingParams {
  // fitness = player type × this (the thesis' playerType * 10).
  double fitness_per_type = 10.0;
  // StaminaUsed = (stamina_max − stamina) × this, so that a fully spent
  // robot (8000 used) costs as much as 80 m of running.
  double stamina_cost_per_unit = 0.01;
};

// An opponent that might be marked.
struct MarkCandidate {
  int opponent = 1;
  Eigen::Vector2d position{0.0, 0.0};
};

// The marking decision of one robot.
struct MarkChoice {
  int opponent = 1;
  // The thesis' Utility(target), >= 0.
  double utility = 0.0;
  // True when every candidate was already marked and this robot joins the
  // marker of the best one.
  bool double_team = false;
};

// The thesis' marking assignment (§4.2.4, GenUtility). Pure functions of
// their arguments; thread-safe.
class Marking {
 public:
  explicit Marking(MarkingParams params = {}) : params_(params) {}

  // Utility(target) = playerType*10 − (DistanceTo(target) + StaminaUsed) if
  // positive, else 0, for robot `self` (position, type, stamina).
  [[nodiscard]] double utility(const world::PlayerEstimate& self, double stamina_max,
                               const Eigen::Vector2d& target) const;

  // Goes through `candidates` (in the caller's order of threat), skipping
  // every opponent in `marked` (those team-mates already cover). Among the
  // remaining ones it picks the highest utility; if all are covered it picks
  // the highest-utility candidate of the whole list and double-teams it.
  // Ties go to the earlier candidate. nullopt when `candidates` is empty.
  [[nodiscard]] std::optional<MarkChoice> choose(const world::PlayerEstimate& self,
                                                 double stamina_max,
                                                 std::span<const MarkCandidate> candidates,
                                                 std::span<const int> marked) const;

  // Whether robot `self_unum`, claiming `target` with wire utility
  // `utility`, must give way to a team-mate's claim in `claims` (their Ut
  // messages): one for the same target with a higher utility, or an equal
  // one from a lower number. Every robot applies the same rule, so exactly
  // one claimant keeps each target; the others choose again with it marked.
  [[nodiscard]] static bool yields(int self_unum, int target, int utility,
                                   std::span<const UtilityMessage> claims);

  // The candidate list the soccer Coordinator uses: the known opponents in
  // our half (x < 0) seen within `max_age` cycles of `world.cycle`, nearest
  // to our goal (−52.5, 0) first, ties by lower number.
  [[nodiscard]] static std::vector<MarkCandidate> candidates(const world::WorldState& world,
                                                             int max_age);

 private:
  MarkingParams params_;
};

}  // namespace hamr::agent::coordinator
