#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace hamr::server::match {

// The values an external team's command is given: `{host}` `{port}` (the
// players' port) `{coach_port}` (the trainer's, server::coach_port)
// `{olcoach_port}` (the online coach's) `{team}` (its team name) `{log_dir}`
// (the match folder).
struct PlaceholderValues {
  std::string host;
  std::string port;
  std::string coach_port;
  std::string olcoach_port;
  std::string team;
  std::string log_dir;
};

// The placeholder names, as written between braces.
inline constexpr std::array<std::string_view, 6> kPlaceholderNames = {
    "host", "port", "coach_port", "olcoach_port", "team", "log_dir"};

// The first `{…}` of `text` (braces included) that is not one of the
// placeholders, or "{" for a brace never closed; nullopt when every brace
// opens a placeholder. A command spec has no other use for braces.
[[nodiscard]] std::optional<std::string> unknown_placeholder(std::string_view text);

// `text` with every placeholder replaced by its value; any other text,
// braces included, is kept as it is (unknown_placeholder refused those).
[[nodiscard]] std::string expand_placeholders(std::string_view text,
                                              const PlaceholderValues& values);

}  // namespace hamr::server::match
