#pragma once

#include <optional>
#include <string>

#include <tl/expected.hpp>

#include "rcss/sensors/sensor_error.hpp"
#include "rcss/sexpr/document.hpp"
#include "rcss/sexpr/value.hpp"

namespace hamr::rcss::sensors {

// Who a heard message comes from (spec §3.3, §8.1).
enum class HearSource {
  Referee,           // `referee`: play modes, goals, cards…
  Self,              // `self`: our own say
  Trainer,           // `coach`: the trainer's say
  OnlineCoachLeft,   // `online_coach_left`
  OnlineCoachRight,  // `online_coach_right`
  Teammate,          // `our`
  Opponent,          // `opp`
  Player,            // v ≤ 7 `(hear TIME DIR MSG)`: a player, side unknown
  NamedPlayer,       // what coaches hear: `(p "TEAM" UNUM)`
};

// `(hear TIME SOURCE …)` in every form: complete and partial teammate and
// opponent messages, referee, self, trainer and coach messages, the old
// `(hear TIME DIR MSG)` forms and the trainer's `(hear referee TIME MSG)`.
// A plain value type.
struct Hear {
  int time = 0;
  HearSource source = HearSource::Referee;
  std::optional<double> direction;  // players: relative to the body
  std::optional<int> unum;          // teammates and named players
  std::optional<std::string> team;  // named players
  // Partial form `(hear T our UNUM)` / `(hear T opp)`: no message text.
  bool partial = false;
  // The message: string contents without quotes, or the remaining atoms
  // joined by spaces (`kick_off_l`, `training Keepaway 1`), or the written
  // CLANG expression (`(freeform "hi all")`).
  std::string message;
  // Online coach messages: the CLANG expression, e.g. `(freeform "hi all")`
  // or `(unsupported_clang)`.
  std::optional<sexpr::Value> clang;

  friend bool operator==(const Hear&, const Hear&) = default;
};

// Reads a parsed `(hear …)` expression. Fails on a wrong head or a form not
// listed above. Never throws.
[[nodiscard]] tl::expected<Hear, SensorError> parse_hear(sexpr::Node message);

}  // namespace hamr::rcss::sensors
