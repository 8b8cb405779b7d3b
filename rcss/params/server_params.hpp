#pragma once

#include <string>
#include <string_view>

#include <tl/expected.hpp>

#include "rcss/params/server_param_list.hpp"
#include "rcss/sexpr/value.hpp"

namespace hamr::rcss::params {

// Every rcssserver server parameter with its v19 default (see
// server_param_list.hpp for the table). A plain value: the simulator and the
// agents receive one and pass it down; there is no global instance.
struct ServerParams {
#define HAMR_DECLARE_PARAM(type, name, default_value, since) type name = default_value;
  HAMR_SERVER_PARAMS(HAMR_DECLARE_PARAM)
#undef HAMR_DECLARE_PARAM

  // The protocol version beyond every client's: parameters sent to monitors
  // and game logs (all of them).
  static constexpr int kMonitorVersion = 999;

  // Sets parameter `name` from its textual value, as given on the command
  // line (`server::synch_mode=true`) or in a server_param message. Booleans
  // take true/false/on/off/1/0, integers decimal digits, reals RCSS numbers,
  // strings anything (surrounding quotes dropped).
  // Errors: "unknown parameter NAME", "bad value V for NAME (expects T)".
  [[nodiscard]] tl::expected<void, std::string> set(std::string_view name, std::string_view value);

  // True when `name` is a server parameter.
  static bool has(std::string_view name);

  // `(server_param (name value)…)` with the parameters a client of protocol
  // `version` receives, in rcssserver's order and number format.
  [[nodiscard]] std::string to_message(int version) const;

  // Reads a `(server_param …)` message. Parameters this build does not know
  // are skipped (a newer server may send more); a known one with a value of
  // the wrong type is an error.
  [[nodiscard]] static tl::expected<ServerParams, std::string> from_message(
      const sexpr::Value& message);

  // Length of a normal half in cycles (half_time is in seconds).
  int half_time_cycles() const;
  // Length of an extra half in cycles.
  int extra_half_time_cycles() const;
  // Player kickable area: player_size + ball_size + kickable_margin.
  double kickable_area() const { return player_size + ball_size + kickable_margin; }
};

}  // namespace hamr::rcss::params
