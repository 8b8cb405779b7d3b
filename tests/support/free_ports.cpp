#include "tests/support/free_ports.hpp"

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>

namespace hamr::test_support {

std::uint16_t free_udp_base(int count) {
  namespace ip = boost::asio::ip;
  boost::asio::io_context io;
  const auto loopback = ip::make_address("127.0.0.1");
  for (int attempt = 0; attempt < 50; ++attempt) {
    std::uint16_t base = 0;
    {
      ip::udp::socket probe(io, ip::udp::endpoint(loopback, 0));
      base = probe.local_endpoint().port();
    }
    if (base + count > 65535) {
      continue;
    }
    bool all = true;
    for (int i = 0; i < count && all; ++i) {
      ip::udp::socket socket(io);
      boost::system::error_code error;
      socket.open(ip::udp::v4(), error);
      socket.bind(ip::udp::endpoint(loopback, static_cast<std::uint16_t>(base + i)), error);
      all = !error;
    }
    if (all) {
      return base;
    }
  }
  return 0;
}

}  // namespace hamr::test_support
