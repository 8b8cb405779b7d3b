#include "tests/support/http/http_client.hpp"

#include <array>
#include <cctype>

#include <boost/asio/ip/address.hpp>
#include <boost/beast/core/string.hpp>
#include <boost/beast/http/read.hpp>
#include <boost/beast/http/string_body.hpp>
#include <boost/beast/http/write.hpp>

namespace hamr::test_http {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;

namespace {

std::string lower(std::string_view text) {
  std::string out(text);
  for (char& c : out) {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

beast::string_view bsv(std::string_view text) { return {text.data(), text.size()}; }

// Runs the io_context until the one operation started by the caller
// completes; tcp_stream's expiry (set by the caller) bounds it.
void run_one_operation(asio::io_context& ioc) {
  ioc.restart();
  ioc.run();
}

}  // namespace

std::string HttpResponse::header(std::string_view name) const {
  const auto it = headers.find(lower(name));
  return it == headers.end() ? std::string() : it->second;
}

HttpClient::HttpClient(std::string host, unsigned short port, std::chrono::milliseconds timeout)
    : host_(std::move(host)), port_(port), timeout_(timeout), stream_(ioc_) {}

bool HttpClient::connected() const { return connected_; }

void HttpClient::close() {
  beast::error_code ec;
  stream_.socket().shutdown(asio::ip::tcp::socket::shutdown_both, ec);
  stream_.close();
  buffer_.clear();
  connected_ = false;
}

tl::expected<void, std::string> HttpClient::ensure_connected() {
  if (connected_) {
    return {};
  }
  beast::error_code ec;
  const auto address = asio::ip::make_address(host_, ec);
  if (ec) {
    return tl::make_unexpected("bad address " + host_ + ": " + ec.message());
  }
  stream_.expires_after(timeout_);
  stream_.async_connect(asio::ip::tcp::endpoint(address, port_),
                        [&ec](beast::error_code result) { ec = result; });
  run_one_operation(ioc_);
  if (ec) {
    return tl::make_unexpected("connect: " + ec.message());
  }
  buffer_.clear();
  connected_ = true;
  return {};
}

tl::expected<void, std::string> HttpClient::send_raw(std::string_view bytes) {
  if (auto connected = ensure_connected(); !connected) {
    return connected;
  }
  beast::error_code ec;
  stream_.expires_after(timeout_);
  asio::async_write(stream_, asio::buffer(bytes.data(), bytes.size()),
                    [&ec](beast::error_code result, std::size_t) { ec = result; });
  run_one_operation(ioc_);
  if (ec) {
    close();
    return tl::make_unexpected("write: " + ec.message());
  }
  return {};
}

tl::expected<HttpResponse, std::string> HttpClient::read_response(bool head_request) {
  if (!connected_) {
    return tl::make_unexpected(std::string("not connected"));
  }
  http::response_parser<http::string_body> parser;
  parser.body_limit(64 * 1024 * 1024);
  parser.skip(head_request);
  beast::error_code ec;
  stream_.expires_after(timeout_);
  http::async_read(stream_, buffer_, parser,
                   [&ec](beast::error_code result, std::size_t) { ec = result; });
  run_one_operation(ioc_);
  if (ec) {
    close();
    return tl::make_unexpected("read: " + ec.message());
  }
  auto message = parser.release();
  HttpResponse response;
  response.status = static_cast<int>(message.result_int());
  for (const auto& field : message) {
    response.headers[lower(std::string_view(field.name_string().data(),
                                            field.name_string().size()))] =
        std::string(field.value());
  }
  response.body = std::move(message.body());
  if (message.need_eof()) {
    close();
  }
  return response;
}

tl::expected<HttpResponse, std::string> HttpClient::request(
    std::string_view method, std::string_view target, std::string_view body,
    const std::vector<std::pair<std::string, std::string>>& headers) {
  http::request<http::string_body> message;
  const auto verb = http::string_to_verb(bsv(method));
  if (verb == http::verb::unknown) {
    message.method_string(bsv(method));
  } else {
    message.method(verb);
  }
  message.target(bsv(target));
  message.version(11);
  message.set(http::field::host, host_ + ":" + std::to_string(port_));
  bool has_type = false;
  for (const auto& [name, value] : headers) {
    message.set(bsv(name), bsv(value));
    has_type = has_type || lower(name) == "content-type";
  }
  if (!body.empty()) {
    message.body() = std::string(body);
    if (!has_type) {
      message.set(http::field::content_type, "application/json");
    }
  }
  message.prepare_payload();

  // A reused keep-alive connection may have been closed by the server since
  // the last request; then the request is tried once on a new connection.
  const bool reused = connected_;
  for (int attempt = 0; attempt < 2; ++attempt) {
    if (auto connected = ensure_connected(); !connected) {
      return tl::make_unexpected(connected.error());
    }
    beast::error_code ec;
    stream_.expires_after(timeout_);
    http::async_write(stream_, message,
                      [&ec](beast::error_code result, std::size_t) { ec = result; });
    run_one_operation(ioc_);
    if (ec) {
      close();
      if (reused && attempt == 0) {
        continue;
      }
      return tl::make_unexpected("write: " + ec.message());
    }
    auto response = read_response(message.method() == http::verb::head);
    if (!response && reused && attempt == 0) {
      continue;
    }
    return response;
  }
  return tl::make_unexpected(std::string("connection closed"));
}

bool HttpClient::wait_closed() {
  if (!connected_) {
    return true;
  }
  std::array<char, 4096> scratch{};
  while (true) {
    beast::error_code ec;
    stream_.expires_after(timeout_);
    stream_.async_read_some(asio::buffer(scratch),
                            [&ec](beast::error_code result, std::size_t) { ec = result; });
    run_one_operation(ioc_);
    if (!ec) {
      continue;
    }
    const bool closed = ec != beast::error::timeout;
    close();
    return closed;
  }
}

}  // namespace hamr::test_http
