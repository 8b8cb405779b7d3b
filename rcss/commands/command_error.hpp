#pragma once

#include <cstddef>
#include <string>

namespace hamr::rcss::commands {

// Why a client datagram was rejected: the exact token rcssserver answers with
// (`illegal_command_form`, `unknown_command`, `illegal_teamname` …) and the
// byte offset in the text where parsing stopped. A plain value type.
struct CommandError {
  std::string token;
  std::size_t offset = 0;

  // The complete reply rcssserver sends, e.g. `(error illegal_command_form)`.
  [[nodiscard]] std::string reply() const { return "(error " + token + ")"; }

  friend bool operator==(const CommandError&, const CommandError&) = default;
};

inline constexpr const char* kIllegalCommandForm = "illegal_command_form";
inline constexpr const char* kUnknownCommand = "unknown_command";
inline constexpr const char* kIllegalObjectForm = "illegal_object_form";
inline constexpr const char* kIllegalMode = "illegal_mode";
inline constexpr const char* kIllegalTeamname = "illegal_teamname";
inline constexpr const char* kIllegalTeamnameOrTooLong = "illegal_teamname_or_too_long_teamname";
inline constexpr const char* kIllegalCoachnameOrTooLong = "illegal_coachname_or_too_long_coachname";
inline constexpr const char* kIllegalClientVersion = "illegal_client_version";

}  // namespace hamr::rcss::commands
