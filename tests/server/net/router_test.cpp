#include "server/net/router.hpp"

#include <stdexcept>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "server/net/responses.hpp"

namespace hamr::server::net {
namespace {

namespace http = boost::beast::http;
using nlohmann::json;

Request make_request(http::verb method, std::string target, std::string body = {}) {
  Request request;
  request.message.method(method);
  request.message.target(target);
  request.message.body() = std::move(body);
  request.message.prepare_payload();
  return request;
}

Router make_router() {
  Router router;
  router.add(http::verb::get, "/api/v1/health",
             [](const RouteContext&) { return json_response(http::status::ok, {{"status", "ok"}}); });
  router.add(http::verb::get, "/api/v1/matches/{id}", [](const RouteContext& context) {
    return json_response(http::status::ok,
                         {{"id", context.param("id")},
                          {"limit", context.target.query_value("limit").value_or("")}});
  });
  router.add(http::verb::post, "/api/v1/matches/{id}/robots/{robot}/kill",
             [](const RouteContext& context) {
               return json_response(http::status::accepted,
                                    {{"match", context.param("id")},
                                     {"robot", context.param("robot")},
                                     {"body", context.request.message.body()}});
             });
  router.add(http::verb::delete_, "/api/v1/matches/{id}",
             [](const RouteContext&) { return json_response(http::status::accepted, json::object()); });
  router.add(http::verb::get, "/api/v1/boom",
             [](const RouteContext&) -> Response { throw std::runtime_error("boom"); });
  return router;
}

json body_of(const Response& response) { return json::parse(response.body()); }

TEST(RouterTest, MatchesLiteralRoute) {
  const auto response = make_router().handle(make_request(http::verb::get, "/api/v1/health"));
  EXPECT_EQ(response.result(), http::status::ok);
  EXPECT_EQ(response[http::field::content_type], "application/json");
  EXPECT_EQ(body_of(response), (json{{"status", "ok"}}));
}

TEST(RouterTest, BindsDecodedParamsAndQuery) {
  const auto response =
      make_router().handle(make_request(http::verb::get, "/api/v1/matches/4%32?limit=5"));
  EXPECT_EQ(body_of(response), (json{{"id", "42"}, {"limit", "5"}}));
}

TEST(RouterTest, PostSeesBodyAndSeveralParams) {
  const auto response = make_router().handle(
      make_request(http::verb::post, "/api/v1/matches/3/robots/left-7/kill", "{}"));
  EXPECT_EQ(response.result(), http::status::accepted);
  EXPECT_EQ(body_of(response), (json{{"match", "3"}, {"robot", "left-7"}, {"body", "{}"}}));
}

TEST(RouterTest, UnknownPathIsRouteNotFound) {
  const auto response = make_router().handle(make_request(http::verb::get, "/api/v1/nothing"));
  EXPECT_EQ(response.result(), http::status::not_found);
  EXPECT_EQ(body_of(response)["error"]["code"], "route.not_found");
}

TEST(RouterTest, EmptyParamSegmentDoesNotMatch) {
  const auto response = make_router().handle(make_request(http::verb::get, "/api/v1/matches/"));
  EXPECT_EQ(response.result(), http::status::not_found);
}

TEST(RouterTest, WrongMethodIsMethodNotAllowedWithAllow) {
  const auto response = make_router().handle(make_request(http::verb::put, "/api/v1/matches/1"));
  EXPECT_EQ(response.result(), http::status::method_not_allowed);
  EXPECT_EQ(body_of(response)["error"]["code"], "method.not_allowed");
  EXPECT_EQ(response[http::field::allow], "DELETE, GET, HEAD");
}

TEST(RouterTest, HeadUsesGetRouteWithoutBody) {
  const auto get = make_router().handle(make_request(http::verb::get, "/api/v1/health"));
  const auto head = make_router().handle(make_request(http::verb::head, "/api/v1/health"));
  EXPECT_EQ(head.result(), http::status::ok);
  EXPECT_TRUE(head.body().empty());
  EXPECT_EQ(head[http::field::content_length], std::to_string(get.body().size()));
}

TEST(RouterTest, BadTargetIsRequestInvalid) {
  const auto response = make_router().handle(make_request(http::verb::get, "/api/v1/matches/%zz"));
  EXPECT_EQ(response.result(), http::status::bad_request);
  EXPECT_EQ(body_of(response)["error"]["code"], "request.invalid");
}

TEST(RouterTest, HandlerExceptionIsInternalError) {
  const auto response = make_router().handle(make_request(http::verb::get, "/api/v1/boom"));
  EXPECT_EQ(response.result(), http::status::internal_server_error);
  EXPECT_EQ(body_of(response)["error"]["code"], "internal");
}

TEST(RouterTest, FallbackTakesUnroutedPaths) {
  Router router = make_router();
  router.set_fallback(
      [](const Request&) { return text_response(http::status::ok, "page", "text/html"); });
  EXPECT_EQ(router.handle(make_request(http::verb::get, "/index.html")).body(), "page");
  EXPECT_EQ(router.handle(make_request(http::verb::put, "/api/v1/matches/1")).result(),
            http::status::method_not_allowed);
}

TEST(RouterTest, ErrorResponseCarriesDetails) {
  const auto response =
      error_response(http::status::bad_request, "request.invalid", "bad body",
                     json::array({{{"field", "left.name"}, {"message", "too long"}}}));
  EXPECT_EQ(body_of(response),
            (json{{"error",
                   {{"code", "request.invalid"},
                    {"message", "bad body"},
                    {"details", json::array({{{"field", "left.name"}, {"message", "too long"}}})}}}}));
  EXPECT_FALSE(body_of(error_response(http::status::not_found, "x", "y"))["error"].contains(
      "details"));
}

}  // namespace
}  // namespace hamr::server::net
