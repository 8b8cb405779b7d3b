#pragma once

#include <functional>
#include <optional>
#include <string>
#include <tl/expected.hpp>
#include <vector>

#include "cli/exit_code.hpp"
#include "cli/invocation.hpp"

namespace hamr::cli {

// Why parsing ended without an Invocation: --help (code Ok, text for
// stdout) or a usage error (code Usage, text for stderr).
struct ParseStop {
  ExitCode code = ExitCode::Usage;
  std::string text;
};

// Looks up an environment variable (HAMR_URL, HAMR_TOKEN); nothing when unset.
using Environment = std::function<std::optional<std::string>(const std::string& name)>;

// Parses hamrctl's arguments (without the program name) into the API call
// they mean: method, target under /api/v1 with its query, and the JSON body
// built from the options (only the fields given; the manager fills in the
// rest). Validates what can be checked without the manager: option types
// and ranges, robot ids (left-N / right-N, N in 1..11), the parameters a
// task kind needs, mutually exclusive server kinds. --url defaults to
// HAMR_URL, --token to HAMR_TOKEN. Pure apart from `environment`.
[[nodiscard]] tl::expected<Invocation, ParseStop> parse_command_line(
    const std::vector<std::string>& args, const Environment& environment);

}  // namespace hamr::cli
