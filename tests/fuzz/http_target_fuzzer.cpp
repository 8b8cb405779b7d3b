// Fuzzes what hamr-manager parses from an HTTP request line before any
// handler sees it: the target parser and percent-decoder, the router (which
// must answer every target with a contract status and never throw) and the
// static-file resolver (which must never serve a file outside its root).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <string_view>

#include "server/net/responses.hpp"
#include "server/net/router.hpp"
#include "server/net/static_files.hpp"
#include "server/net/target.hpp"

namespace {

namespace http = boost::beast::http;
namespace net = hamr::server::net;

std::filesystem::path fuzz_base() {
  return std::filesystem::temp_directory_path() /
         ("hamr-http-fuzz-" + std::to_string(::getpid()));
}

struct Fixture {
  net::Router router;
  std::unique_ptr<net::StaticFiles> files;
};

Fixture& fixture() {
  static Fixture* instance = [] {
    auto* made = new Fixture;
    const auto base = fuzz_base();
    std::filesystem::create_directories(base / "web" / "sub");
    std::ofstream(base / "web" / "index.html") << "index";
    std::ofstream(base / "web" / "sub" / "a.js") << "js";
    std::ofstream(base / "secret.txt") << "secret";
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(fuzz_base(), ec);
    });
    made->files = std::make_unique<net::StaticFiles>(base / "web");
    made->router.add(http::verb::get, "/api/v1/matches/{id}", [](const net::RouteContext& c) {
      return net::json_response(http::status::ok, {{"id", c.param("id")}});
    });
    made->router.add(http::verb::post, "/api/v1/matches/{id}/robots/{robot}/kill",
                     [](const net::RouteContext& c) {
                       return net::json_response(http::status::accepted,
                                                 {{"robot", c.param("robot")}});
                     });
    const auto* files = made->files.get();
    made->router.set_fallback([files](const net::Request& r) { return files->serve(r); });
    return made;
  }();
  return *instance;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) {
    return 0;
  }
  const auto method = data[0] % 3 == 0   ? http::verb::get
                      : data[0] % 3 == 1 ? http::verb::post
                                         : http::verb::head;
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);

  const auto decoded = net::percent_decode(text, true);
  if (decoded && decoded->find('\0') != std::string::npos) {
    std::abort();
  }
  const auto target = net::parse_target(text);
  if (target) {
    for (const auto& segment : target->segments) {
      if (segment.find('\0') != std::string::npos) {
        std::abort();
      }
    }
  }

  net::Request request;
  request.message.method(method);
  request.message.target(boost::beast::string_view(text.data(), text.size()));
  const auto response = fixture().router.handle(request);
  const auto status = response.result_int();
  if (status != 200 && status != 202 && status != 304 && status != 400 && status != 404 &&
      status != 405) {
    std::abort();
  }
  // Only the two files inside the root may ever be served.
  if (status == 200 && method == http::verb::get && response.body() != "index" &&
      response.body() != "js" && !response.body().starts_with('{')) {
    std::abort();
  }
  return 0;
}
