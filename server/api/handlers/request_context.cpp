#include "server/api/handlers/request_context.hpp"

#include <fmt/format.h>

#include <charconv>
#include <limits>
#include <optional>
#include <string_view>

#include "server/net/responses.hpp"

namespace hamr::server::api::handlers {
namespace {

namespace http = boost::beast::http;

// A decimal without sign or leading zeros in [1, high]; nullopt otherwise.
std::optional<std::int64_t> positive(std::string_view text, std::int64_t high) {
  if (text.empty() || text.size() > 18 || text.front() == '0') {
    return std::nullopt;
  }
  std::int64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || value < 1 || value > high) {
    return std::nullopt;
  }
  return value;
}

}  // namespace

net::Response error_response(const ApiError& error) {
  const auto body = error.to_json();
  const auto& inner = body.at("error");
  return net::error_response(static_cast<http::status>(error.status), error.code, error.message,
                             inner.contains("details") ? inner.at("details") : nlohmann::json());
}

net::Response render(const tl::expected<nlohmann::json, ApiError>& result, http::status status) {
  if (!result) {
    return error_response(result.error());
  }
  return net::json_response(status, *result);
}

tl::expected<nlohmann::json, ApiError> json_body(const net::RouteContext& context) {
  const auto& text = context.request.message.body();
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    return nlohmann::json::object();
  }
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& error) {
    return tl::make_unexpected(
        ApiError::bad_json(fmt::format("body is not JSON: {}", error.what())));
  }
}

tl::expected<std::int64_t, ApiError> match_id(const net::RouteContext& context) {
  const auto text = context.param("id");
  if (auto id = positive(text, std::numeric_limits<std::int64_t>::max())) {
    return *id;
  }
  return tl::make_unexpected(
      ApiError::not_found("match.not_found", fmt::format("no match {}", text)));
}

tl::expected<store::RobotId, ApiError> robot_id(const net::RouteContext& context) {
  const auto text = context.param("robot");
  if (auto robot = store::RobotId::parse(text)) {
    return *robot;
  }
  return tl::make_unexpected(ApiError::not_found(
      "robot.not_found", fmt::format("no robot {} (robots are left-N or right-N)", text)));
}

tl::expected<int, ApiError> task_id(const net::RouteContext& context) {
  const auto text = context.param("task");
  if (auto id = positive(text, 99)) {
    return static_cast<int>(*id);
  }
  return tl::make_unexpected(ApiError::not_found("task.not_found", fmt::format("no task {}", text)));
}

QueryParams query(const net::RouteContext& context) {
  return make_query_params(context.target.query);
}

}  // namespace hamr::server::api::handlers
