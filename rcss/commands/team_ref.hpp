#pragma once

#include <string>

namespace hamr::rcss::commands {

// How a player names a team in `attentionto` and `ear`: relative to itself
// (`our`, `opp`), by absolute side (`l`/`left`, `r`/`right`) or by name.
enum class TeamSelector { Our, Opp, Left, Right, Named };

// A team reference; `name` is set only for TeamSelector::Named. A plain value.
struct TeamRef {
  TeamSelector selector = TeamSelector::Our;
  std::string name;

  friend bool operator==(const TeamRef&, const TeamRef&) = default;
};

}  // namespace hamr::rcss::commands
