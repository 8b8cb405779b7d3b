#include "server/net/auth.hpp"

#include <gtest/gtest.h>

namespace hamr::server::net {
namespace {

namespace http = boost::beast::http;

Request request_with(std::string target, std::string authorization = {}) {
  Request request;
  request.message.method(http::verb::get);
  request.message.target(target);
  if (!authorization.empty()) {
    request.message.set(http::field::authorization, authorization);
  }
  return request;
}

TEST(AuthTest, ConstantTimeEqualComparesWholeTexts) {
  EXPECT_TRUE(constant_time_equal("secret", "secret"));
  EXPECT_TRUE(constant_time_equal("", ""));
  EXPECT_FALSE(constant_time_equal("secret", "secreT"));
  EXPECT_FALSE(constant_time_equal("secret", "secret2"));
  EXPECT_FALSE(constant_time_equal("secret", ""));
  EXPECT_FALSE(constant_time_equal(std::string_view("a\0", 2), "a"));
}

TEST(AuthTest, BearerHeaderIsValidMissingOrInvalid) {
  EXPECT_EQ(check_token(request_with("/x", "Bearer tok"), "tok"), TokenCheck::Valid);
  EXPECT_EQ(check_token(request_with("/x", "bearer tok"), "tok"), TokenCheck::Valid);
  EXPECT_EQ(check_token(request_with("/x"), "tok"), TokenCheck::Missing);
  EXPECT_EQ(check_token(request_with("/x", "Bearer nope"), "tok"), TokenCheck::Invalid);
  EXPECT_EQ(check_token(request_with("/x", "Basic dG9rOg=="), "tok"), TokenCheck::Invalid);
  EXPECT_EQ(check_token(request_with("/x", "Bearer "), "tok"), TokenCheck::Invalid);
}

TEST(AuthTest, QueryTokenOnlyWhenAllowed) {
  EXPECT_EQ(check_token(request_with("/s?match=1&token=tok"), "tok", true), TokenCheck::Valid);
  EXPECT_EQ(check_token(request_with("/s?token=bad"), "tok", true), TokenCheck::Invalid);
  EXPECT_EQ(check_token(request_with("/s?token=tok"), "tok", false), TokenCheck::Missing);
  EXPECT_EQ(check_token(request_with("/s?token=tok", "Bearer bad"), "tok", true),
            TokenCheck::Invalid);
}

TEST(AuthTest, LoopbackAddresses) {
  using boost::asio::ip::make_address;
  EXPECT_TRUE(is_loopback(make_address("127.0.0.1")));
  EXPECT_TRUE(is_loopback(make_address("127.3.2.1")));
  EXPECT_TRUE(is_loopback(make_address("::1")));
  EXPECT_TRUE(is_loopback(make_address("::ffff:127.0.0.1")));
  EXPECT_FALSE(is_loopback(make_address("0.0.0.0")));
  EXPECT_FALSE(is_loopback(make_address("192.168.1.10")));
  EXPECT_FALSE(is_loopback(make_address("::")));
  EXPECT_FALSE(is_loopback(make_address("::ffff:10.0.0.1")));
}

}  // namespace
}  // namespace hamr::server::net
