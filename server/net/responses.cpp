#include "server/net/responses.hpp"

#include <boost/beast/core/string.hpp>
#include <boost/beast/http/field.hpp>

namespace hamr::server::net {

namespace http = boost::beast::http;

Response json_response(http::status status, const nlohmann::json& body) {
  Response response{status, 11};
  response.set(http::field::content_type, "application/json");
  response.body() = body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  response.prepare_payload();
  return response;
}

Response error_response(http::status status, std::string_view code, std::string_view message,
                        const nlohmann::json& details) {
  nlohmann::json error{{"code", code}, {"message", message}};
  if (!details.is_null()) {
    error["details"] = details;
  }
  return json_response(status, nlohmann::json{{"error", std::move(error)}});
}

Response text_response(http::status status, std::string body, std::string_view content_type) {
  Response response{status, 11};
  response.set(http::field::content_type,
               boost::beast::string_view(content_type.data(), content_type.size()));
  response.body() = std::move(body);
  response.prepare_payload();
  return response;
}

}  // namespace hamr::server::net
