#pragma once

#include <string>
#include <string_view>

#include <boost/beast/http/status.hpp>
#include <nlohmann/json.hpp>

#include "server/net/handler.hpp"

namespace hamr::server::net {

// `body` serialised as the response body, Content-Type application/json.
[[nodiscard]] Response json_response(boost::beast::http::status status,
                                     const nlohmann::json& body);

// The contract's error body:
// {"error":{"code":CODE,"message":MESSAGE[,"details":DETAILS]}};
// details is left out when it is null.
[[nodiscard]] Response error_response(boost::beast::http::status status, std::string_view code,
                                      std::string_view message,
                                      const nlohmann::json& details = nullptr);

// A text body with the given Content-Type (e.g. "text/plain; charset=utf-8").
[[nodiscard]] Response text_response(boost::beast::http::status status, std::string body,
                                     std::string_view content_type);

}  // namespace hamr::server::net
