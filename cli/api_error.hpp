#pragma once

#include <string>

#include "cli/net/transport.hpp"

namespace hamr::cli {

// The text hamrctl prints on stderr for a response that is not a success:
// "error: <code>: <message>" from the API's error object, then one line
// "  <field>: <message>" per validation detail. A body that is not the
// API's error JSON gives "error: HTTP <status>: <first line of the body>".
// Always ends with a newline.
[[nodiscard]] std::string format_api_error(const net::ApiResponse& response);

// "error: <message>" for a call that got no response at all.
[[nodiscard]] std::string format_transport_error(const net::TransportError& error);

}  // namespace hamr::cli
