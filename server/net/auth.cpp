#include "server/net/auth.hpp"

#include <cstddef>

#include <boost/beast/http/field.hpp>

#include "server/net/target.hpp"

namespace hamr::server::net {

bool constant_time_equal(std::string_view a, std::string_view b) {
  // Every byte of the longer text is visited whatever the contents, so the
  // time reveals the lengths only.
  const std::size_t length = a.size() > b.size() ? a.size() : b.size();
  unsigned difference = a.size() == b.size() ? 0U : 1U;
  for (std::size_t i = 0; i < length; ++i) {
    const auto x = i < a.size() ? static_cast<unsigned char>(a[i]) : 0U;
    const auto y = i < b.size() ? static_cast<unsigned char>(b[i]) : 0U;
    difference |= x ^ y;
  }
  return difference == 0;
}

TokenCheck check_token(const Request& request, std::string_view expected,
                       bool allow_query_token) {
  const auto header = request.message.find(boost::beast::http::field::authorization);
  if (header != request.message.end()) {
    constexpr std::string_view kScheme = "Bearer ";
    const std::string_view value(header->value().data(), header->value().size());
    if (value.size() <= kScheme.size()) {
      return TokenCheck::Invalid;
    }
    for (std::size_t i = 0; i < kScheme.size(); ++i) {
      const char c = value[i];
      const char lower = (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
      const char want = (kScheme[i] >= 'A' && kScheme[i] <= 'Z')
                            ? static_cast<char>(kScheme[i] - 'A' + 'a')
                            : kScheme[i];
      if (lower != want) {
        return TokenCheck::Invalid;
      }
    }
    return constant_time_equal(value.substr(kScheme.size()), expected) ? TokenCheck::Valid
                                                                        : TokenCheck::Invalid;
  }
  if (allow_query_token) {
    const std::string_view raw(request.message.target().data(),
                               request.message.target().size());
    const auto target = parse_target(raw);
    if (target) {
      if (const auto token = target->query_value("token")) {
        return constant_time_equal(*token, expected) ? TokenCheck::Valid : TokenCheck::Invalid;
      }
    }
  }
  return TokenCheck::Missing;
}

bool is_loopback(const boost::asio::ip::address& address) {
  if (address.is_v4()) {
    return address.to_v4().is_loopback();
  }
  const auto v6 = address.to_v6();
  if (v6.is_v4_mapped()) {
    return boost::asio::ip::make_address_v4(boost::asio::ip::v4_mapped, v6).is_loopback();
  }
  return v6.is_loopback();
}

}  // namespace hamr::server::net
