#pragma once

#include <string_view>

#include <boost/asio/ip/address.hpp>

#include "server/net/handler.hpp"

namespace hamr::server::net {

// What a request's credentials amount to against the expected token.
enum class TokenCheck { Valid, Missing, Invalid };

// Compares in time that depends only on the lengths, not on where the
// texts first differ.
[[nodiscard]] bool constant_time_equal(std::string_view a, std::string_view b);

// Checks `Authorization: Bearer TOKEN` against `expected` (constant-time).
// When `allow_query_token` (WebSocket upgrades: browsers cannot set
// headers), a `token=` query parameter is accepted as well when the header is
// absent. A header that is not of the Bearer scheme counts as Invalid.
[[nodiscard]] TokenCheck check_token(const Request& request, std::string_view expected,
                                     bool allow_query_token = false);

// Whether `address` is a loopback address (127.0.0.0/8, ::1, or an
// IPv4-mapped loopback).
[[nodiscard]] bool is_loopback(const boost::asio::ip::address& address);

}  // namespace hamr::server::net
