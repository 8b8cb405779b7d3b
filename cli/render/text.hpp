#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace hamr::cli::render {

// Small formatting rules every view shares, so the same value reads the
// same everywhere. Pure functions.

// A JSON value as a table cell: "-" for null or missing, strings as they
// are, booleans "yes"/"no", integers as integers, reals with one decimal,
// arrays of scalars comma-separated, objects as compact "k=v" pairs.
[[nodiscard]] std::string cell(const nlohmann::json& value);

// `object[key]` as a cell; "-" when `object` is not an object or lacks it.
[[nodiscard]] std::string field(const nlohmann::json& object, const char* key);

// A cycle with its match clock at 10 cycles a second: "1234 (2:03)".
[[nodiscard]] std::string cycle_clock(const nlohmann::json& cycle);

// An API timestamp "2026-12-15T02:00:00Z" as "2026-12-15 02:00:00 UTC";
// "-" for null.
[[nodiscard]] std::string timestamp(const nlohmann::json& value);

// Seconds from one API timestamp to another, or nothing if either is null
// or not in the API's format.
[[nodiscard]] std::optional<long> seconds_between(const nlohmann::json& from,
                                                  const nlohmann::json& to);

// A duration in seconds as "45s", "5m 03s" or "2h 01m 09s".
[[nodiscard]] std::string duration(long seconds);

// "left/right" name with architecture: "HAMR (hamr)".
[[nodiscard]] std::string team(const nlohmann::json& side);

// The footer under a page of a list: "" when the page holds everything,
// else "rows 101-200 of 512 (--offset 200 for more)\n".
[[nodiscard]] std::string page_footer(const nlohmann::json& list);

// Aligned "key  value" lines, each ending with '\n', for one object's
// fields (match show, task show, summary).
[[nodiscard]] std::string key_values(const std::vector<std::pair<std::string, std::string>>& rows);

}  // namespace hamr::cli::render
