#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "server/net/handler.hpp"

namespace hamr::server::net {

// Serves the files under a web root for GET and HEAD (others: 405).
// - "/" and any path without a file extension that does not start with
//   `api_prefix` and names no file get index.html (a client-side router).
// - Content-Type from the extension, Content-Length, a weak ETag from size
//   and modification time (If-None-Match answered 304), Last-Modified, and
//   Cache-Control: no-cache so a browser revalidates.
// - Paths cannot leave the root: ".." segments (also when percent-encoded),
//   backslashes, NUL, empty segments and dot-files are refused (404 so as
//   not to reveal anything), and a resolved file (symlinks followed) outside
//   the canonical root is refused.
// - Missing file: 404 route.not_found (JSON).
// Thread-safety: immutable after construction; serve() may run on many
// threads at once. Reads each file per request (no cache).
class StaticFiles {
 public:
  // `root` should exist; if it does not, every request gets 404.
  explicit StaticFiles(std::filesystem::path root, std::string api_prefix = "/api/");

  [[nodiscard]] Response serve(const Request& request) const;

 private:
  [[nodiscard]] std::optional<std::filesystem::path> resolve(const std::string& target) const;
  [[nodiscard]] Response file_response(const Request& request,
                                       const std::filesystem::path& file) const;

  std::filesystem::path root_;
  std::string api_prefix_;
};

}  // namespace hamr::server::net
