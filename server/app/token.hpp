#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include <tl/expected.hpp>

namespace hamr::server::app {

// The API token and, when it was generated, the file it was written to.
struct Token {
  std::string value;
  std::optional<std::filesystem::path> written_to;
};

// The contract's token rule: the HAMR_TOKEN environment variable when set
// and non-empty, else the contents of `token_file` (surrounding whitespace
// trimmed; an unreadable or empty file is an error), else 32 random bytes as
// hex, written to <db_dir>/hamr-token with mode 0600.
[[nodiscard]] tl::expected<Token, std::string> resolve_token(
    const std::optional<std::filesystem::path>& token_file, const std::filesystem::path& db_dir);

}  // namespace hamr::server::app
