#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>
#include <tl/expected.hpp>

#include "server/experiment/plan.hpp"

namespace hamr::server::experiment {

// A shard's result bundle (docs/bundles.md): a directory holding
// kBundleDatabase, an SQLite database of the manager's schema with the
// experiment, the shard's games and their matches, and kBundleManifest,
// which says what it is. The manifest is written last, so a bundle without
// one is a shard that did not finish.
inline constexpr const char* kBundleDatabase = "bundle.sqlite";
inline constexpr const char* kBundleManifest = "manifest.json";
// The manifest's own format (its "format" field).
inline constexpr int kBundleFormat = 1;

// What manifest.json says.
struct BundleManifest {
  int format = kBundleFormat;
  std::string plan_name;
  // plan_digest of the plan the shard played.
  std::string plan_digest;
  int shard = 0;
  int of = 1;
  // The shard's games as (arm, game), in plan order (shard_games).
  std::vector<std::pair<int, int>> games;
  // PRAGMA user_version of the bundle's database (the manager's
  // latest_schema_version() when it was written).
  int schema_version = 0;
  // The hamr-manager that played the games (kProgramVersion).
  std::string program_version;
};

// The version of the programs of this build ("0.1.0", CMake's project
// version).
[[nodiscard]] const char* program_version();

// What identifies a plan's games across machines: "sha1:" and the hex SHA-1
// of its normalised document (plan_to_json, keys sorted) without `parallel`,
// which decides how many games run at once and nothing about any game. Two
// plans with the same digest play the same games with the same seeds.
[[nodiscard]] std::string plan_digest(const Plan& plan);
// The same for a stored plan document (the experiments.plan column).
[[nodiscard]] std::string plan_digest(const nlohmann::json& document);

[[nodiscard]] nlohmann::json to_json(const BundleManifest& manifest);
// Reads a manifest document; the first problem found as the error. Never
// throws.
[[nodiscard]] tl::expected<BundleManifest, std::string> parse_manifest(
    const nlohmann::json& document);
// Reads `directory`/manifest.json. Never throws.
[[nodiscard]] tl::expected<BundleManifest, std::string> read_manifest(
    const std::filesystem::path& directory);
// Writes `directory`/manifest.json (through a temporary file renamed over
// it, so a reader never sees half a manifest). Never throws.
[[nodiscard]] tl::expected<void, std::string> write_manifest(
    const std::filesystem::path& directory, const BundleManifest& manifest);

}  // namespace hamr::server::experiment
