#include "server/app/token.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>

namespace hamr::server::app {
namespace {

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) {
    return "";
  }
  const auto last = text.find_last_not_of(" \t\r\n");
  return text.substr(first, last - first + 1);
}

std::string random_hex(std::size_t bytes) {
  std::random_device device;
  std::string text;
  for (std::size_t i = 0; i < bytes; ++i) {
    text += fmt::format("{:02x}", device() & 0xffU);
  }
  return text;
}

}  // namespace

tl::expected<Token, std::string> resolve_token(
    const std::optional<std::filesystem::path>& token_file, const std::filesystem::path& db_dir) {
  if (const char* env = std::getenv("HAMR_TOKEN"); env != nullptr && *env != '\0') {
    return Token{env, std::nullopt};
  }
  if (token_file) {
    std::ifstream in(*token_file);
    if (!in) {
      return tl::make_unexpected(fmt::format("cannot read token file {}", token_file->string()));
    }
    std::stringstream text;
    text << in.rdbuf();
    auto value = trim(text.str());
    if (value.empty()) {
      return tl::make_unexpected(fmt::format("token file {} is empty", token_file->string()));
    }
    return Token{std::move(value), std::nullopt};
  }
  Token token{random_hex(32), db_dir / "hamr-token"};
  const auto path = token.written_to->string();
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0) {
    return tl::make_unexpected(fmt::format("cannot write {}: {}", path, std::strerror(errno)));
  }
  // An existing file keeps its mode through O_CREAT: tighten it.
  const bool ok = ::fchmod(fd, 0600) == 0 &&
                  ::write(fd, token.value.data(), token.value.size()) ==
                      static_cast<ssize_t>(token.value.size()) &&
                  ::write(fd, "\n", 1) == 1;
  ::close(fd);
  if (!ok) {
    return tl::make_unexpected(fmt::format("cannot write {}", path));
  }
  return token;
}

}  // namespace hamr::server::app
