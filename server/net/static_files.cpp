#include "server/net/static_files.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <ctime>
#include <fstream>
#include <iterator>
#include <sstream>
#include <system_error>

#include <boost/beast/core/string.hpp>
#include <boost/beast/http/field.hpp>
#include <fmt/format.h>

#include "server/net/mime_types.hpp"
#include "server/net/responses.hpp"
#include "server/net/target.hpp"

namespace hamr::server::net {

namespace fs = std::filesystem;
namespace http = boost::beast::http;

namespace {

std::string http_date(std::time_t time) {
  std::tm utc{};
  gmtime_r(&time, &utc);
  char text[64];
  const auto size = std::strftime(text, sizeof text, "%a, %d %b %Y %H:%M:%S GMT", &utc);
  return std::string(text, size);
}

bool is_within(const fs::path& root, const fs::path& path) {
  const auto [root_end, path_it] = std::mismatch(root.begin(), root.end(), path.begin(), path.end());
  return root_end == root.end();
}

bool safe_segment(const std::string& segment) {
  return !segment.empty() && segment.front() != '.' &&
         segment.find_first_of(std::string_view("/\\\0:", 4)) == std::string::npos;
}

Response not_found(std::string_view path) {
  return error_response(http::status::not_found, "route.not_found",
                        fmt::format("no file for {}", path));
}

}  // namespace

StaticFiles::StaticFiles(fs::path root, std::string api_prefix)
    : api_prefix_(std::move(api_prefix)) {
  std::error_code ec;
  root_ = fs::canonical(root, ec);
  if (ec) {
    root_.clear();
  }
}

std::optional<fs::path> StaticFiles::resolve(const std::string& raw_target) const {
  if (root_.empty()) {
    return std::nullopt;
  }
  const auto target = parse_target(raw_target);
  if (!target) {
    return std::nullopt;
  }
  auto segments = target->segments;
  if (!segments.empty() && segments.back().empty()) {
    segments.pop_back();
  }
  fs::path path = root_;
  for (const auto& segment : segments) {
    if (!safe_segment(segment)) {
      return std::nullopt;
    }
    path /= segment;
  }
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    path /= "index.html";
  } else if (!fs::exists(path, ec)) {
    const bool api = target->path.rfind(api_prefix_, 0) == 0 ||
                     target->path + "/" == api_prefix_;
    const bool has_extension =
        !segments.empty() && segments.back().find('.') != std::string::npos;
    if (api || has_extension) {
      return std::nullopt;
    }
    path = root_ / "index.html";
  }
  // Symlinks are followed here; whatever they lead to must stay in the root.
  const auto resolved = fs::weakly_canonical(path, ec);
  if (ec || !is_within(root_, resolved) || !fs::is_regular_file(resolved, ec)) {
    return std::nullopt;
  }
  return resolved;
}

Response StaticFiles::serve(const Request& request) const {
  const auto method = request.message.method();
  const std::string raw(request.message.target());
  if (method != http::verb::get && method != http::verb::head) {
    Response response = error_response(http::status::method_not_allowed, "method.not_allowed",
                                       "static files answer GET and HEAD only");
    response.set(http::field::allow, "GET, HEAD");
    return response;
  }
  const auto file = resolve(raw);
  if (!file) {
    return not_found(raw.substr(0, raw.find('?')));
  }
  return file_response(request, *file);
}

Response StaticFiles::file_response(const Request& request, const fs::path& file) const {
  struct stat info {};
  if (::stat(file.c_str(), &info) != 0) {
    return not_found(std::string(request.message.target()));
  }
  const auto etag = fmt::format("W/\"{:x}-{:x}.{:x}\"", info.st_size, info.st_mtim.tv_sec,
                                info.st_mtim.tv_nsec);
  const auto last_modified = http_date(info.st_mtim.tv_sec);

  const auto if_none_match = request.message.find(http::field::if_none_match);
  if (if_none_match != request.message.end() &&
      std::string_view(if_none_match->value().data(), if_none_match->value().size()) == etag) {
    Response response{http::status::not_modified, 11};
    response.set(http::field::etag, etag);
    response.set(http::field::last_modified, last_modified);
    response.set(http::field::cache_control, "no-cache");
    return response;
  }

  std::ifstream in(file, std::ios::binary);
  if (!in) {
    return not_found(std::string(request.message.target()));
  }
  std::string body{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};

  Response response{http::status::ok, 11};
  const auto type = mime_type(file.filename().string());
  response.set(http::field::content_type, boost::beast::string_view(type.data(), type.size()));
  response.set(http::field::etag, etag);
  response.set(http::field::last_modified, last_modified);
  response.set(http::field::cache_control, "no-cache");
  response.set("X-Content-Type-Options", "nosniff");
  if (request.message.method() == http::verb::head) {
    response.content_length(body.size());
  } else {
    response.body() = std::move(body);
    response.prepare_payload();
  }
  return response;
}

}  // namespace hamr::server::net
