#pragma once

#include <string_view>

#include "cli/net/transport.hpp"

namespace hamr::cli {

// hamrctl's exit statuses; `hamrctl --help` and docs/hamrctl.md list them.
enum class ExitCode : int {
  Ok = 0,
  // Anything not covered below (an unexpected HTTP status, a response
  // that is not the JSON the API promises).
  Other = 1,
  // The command line was wrong (unknown command, missing or bad option).
  Usage = 2,
  // The match, robot, task or route does not exist (404).
  NotFound = 3,
  // The manager refused the request (400 validation, 409 conflict, 413).
  Refused = 4,
  // No token or a wrong one (401, 403).
  Auth = 5,
  // The manager could not be reached or did not answer in time.
  Unreachable = 6,
  // The manager failed (5xx).
  ServerError = 7,
};

// The exit status for an HTTP status: 2xx Ok, 404 NotFound, 400/409/413/422
// Refused, 401/403 Auth, 5xx ServerError, anything else Other.
[[nodiscard]] ExitCode exit_code_for_status(int status);

// The exit status for a call that got no response: Unreachable, except a
// declined WebSocket handshake, which maps as its HTTP status does.
[[nodiscard]] ExitCode exit_code_for(const net::TransportError& error);

// The lines `hamrctl --help` ends with: one per exit status.
[[nodiscard]] std::string_view exit_code_help();

}  // namespace hamr::cli
