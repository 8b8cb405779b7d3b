#include "cli/api_error.hpp"

#include <gtest/gtest.h>

namespace hamr::cli {
namespace {

TEST(ApiErrorTest, PrintsCodeAndMessage) {
  EXPECT_EQ(format_api_error({404, "application/json",
                              R"({"error":{"code":"match.not_found","message":"no match 42"}})"}),
            "error: match.not_found: no match 42\n");
}

TEST(ApiErrorTest, PrintsEveryValidationDetail) {
  EXPECT_EQ(format_api_error(
                {400, "application/json",
                 R"({"error":{"code":"request.invalid","message":"invalid match","details":[)"
                 R"({"field":"left.name","message":"must be 1-15 characters of [A-Za-z0-9_-]"},)"
                 R"({"field":"right.players","message":"must be in 1..11"}]}})"}),
            "error: request.invalid: invalid match\n"
            "  left.name: must be 1-15 characters of [A-Za-z0-9_-]\n"
            "  right.players: must be in 1..11\n");
}

TEST(ApiErrorTest, ABodyThatIsNotTheErrorJsonShowsTheStatus) {
  EXPECT_EQ(format_api_error({502, "text/html", "<h1>Bad gateway</h1>\nmore"}),
            "error: HTTP 502: <h1>Bad gateway</h1>\n");
  EXPECT_EQ(format_api_error({500, "", ""}), "error: HTTP 500\n");
  EXPECT_EQ(format_api_error({500, "application/json", R"({"error":"flat"})"}),
            "error: HTTP 500: {\"error\":\"flat\"}\n");
}

TEST(ApiErrorTest, TransportErrorsPrintTheirMessage) {
  EXPECT_EQ(format_transport_error(
                {net::TransportError::Kind::Connect, "cannot connect to 127.0.0.1:1: refused", {}}),
            "error: cannot connect to 127.0.0.1:1: refused\n");
  EXPECT_EQ(format_transport_error(
                {net::TransportError::Kind::Declined, "declined",
                 net::ApiResponse{401, "application/json",
                                  R"({"error":{"code":"auth.required","message":"no token"}})"}}),
            "error: auth.required: no token\n");
}

}  // namespace
}  // namespace hamr::cli
