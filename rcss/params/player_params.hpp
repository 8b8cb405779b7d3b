#pragma once

#include <string>
#include <string_view>

#include <tl/expected.hpp>

#include "rcss/params/player_param_list.hpp"
#include "rcss/sexpr/value.hpp"

namespace hamr::rcss::params {

// Every rcssserver player parameter (`player::…` options: the ranges the
// heterogeneous player types are drawn from, substitution limits, the type
// seed) with its v19 default; see player_param_list.hpp for the table. A
// plain value like ServerParams: passed down, never global, not synchronized.
struct PlayerParams {
#define HAMR_DECLARE_PARAM(type, name, default_value, since) type name = default_value;
  HAMR_PLAYER_PARAMS(HAMR_DECLARE_PARAM)
#undef HAMR_DECLARE_PARAM

  // Sets parameter `name` from its textual value (`player::pt_max=2` on the
  // command line, or a player_param message entry). Booleans take
  // true/false/on/off/1/0, integers decimal digits, reals RCSS numbers.
  // Errors: "unknown parameter NAME", "bad value 'V' for NAME (expects T)";
  // the parameter keeps its old value on error.
  [[nodiscard]] tl::expected<void, std::string> set(std::string_view name, std::string_view value);

  // True when `name` is a player parameter.
  static bool has(std::string_view name);

  // `(player_param (name value)…)` with the parameters a client of protocol
  // `version` receives, sorted by name, numbers as rcssserver prints them,
  // booleans as 0/1. Byte-identical to rcssserver 19's message.
  [[nodiscard]] std::string to_message(int version) const;

  // Reads a `(player_param …)` message. Unknown names are skipped (a newer
  // server may send more); a known name with a malformed value is an error.
  [[nodiscard]] static tl::expected<PlayerParams, std::string> from_message(
      const sexpr::Value& message);
};

}  // namespace hamr::rcss::params
