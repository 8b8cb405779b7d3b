#pragma once

namespace hamr::rcss::commands {

// A disciplinary card: given by a monitor (`dispcard`), reported in
// sense_body `(foul … (card …))` and fullstate.
enum class Card { Yellow, Red };

}  // namespace hamr::rcss::commands
