#pragma once

#include <cstdint>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <tl/expected.hpp>

#include "server/api/api_error.hpp"
#include "server/store/telemetry_writer.hpp"

namespace hamr::server::experiment {

// What POST /experiments/import asks: bundle directories as the manager's
// machine sees them (absolute paths), and optionally the experiment to
// merge them into.
struct ImportRequest {
  std::vector<std::filesystem::path> bundles;
  std::optional<std::int64_t> experiment;
};

inline constexpr std::size_t kMaxBundlesPerImport = 4096;

// Validates {"bundles": [PATH, ...], "experiment": ID}: 1..4096 absolute
// paths, an experiment id >= 1 if given, no other field. Every problem is
// one detail of a 400 request.invalid. Never throws.
[[nodiscard]] tl::expected<ImportRequest, api::ApiError> parse_import_request(
    const nlohmann::json& body);

// Merges shard bundles (docs/bundles.md) into the manager's database.
//
// Every bundle is checked before anything is written: its manifest, its
// database's schema version (equal to the manager's, else 409
// bundle.schema_mismatch), its plan (the digest of the plan stored in it
// must be the manifest's, else 400 bundle.invalid), and all bundles of one
// import must be of one plan (else 409 bundle.plan_mismatch). The target is
// the experiment named, else the newest experiment of the same plan digest,
// else a new one recorded from the bundles' plan (status stopped until all
// its games are in); a target of another plan is refused (409
// bundle.plan_mismatch), a running one too (409 experiment.running: its
// runner plays those games).
//
// Then each played game of each manifest (finished, failed or stopped in
// the bundle) whose game is still pending in the target is copied: its
// match with every row of its history (new ids, the same order), its game
// files (<bundle>/matches/<id>/ to <matches_dir>/<new id>/), and its
// outcome; games the target already has are left alone, so importing a
// bundle again changes nothing. A game's outcome is written last, after its
// match, so a failure halfway leaves no game imported (its partial match
// is deleted). When no game of the target is left pending it is finished.
//
// One import runs at a time (a mutex); every write goes through the
// writer. Thread-safe.
class BundleImporter {
 public:
  // `matches_dir`: where the manager keeps match folders (empty: game files
  // are not copied).
  BundleImporter(store::TelemetryWriter& writer, std::filesystem::path matches_dir);

  // The import's result: {"experiment": id, "created": bool, "bundles":
  // [{"path", "shard", "of", "games", "imported", "already", "unplayed"}]},
  // or the error refusing it (nothing written then, except after a storage
  // failure in the middle: the games imported before it stay).
  [[nodiscard]] tl::expected<nlohmann::json, api::ApiError> import(const ImportRequest& request);

 private:
  store::TelemetryWriter& writer_;
  std::filesystem::path matches_dir_;
  std::mutex mutex_;
};

}  // namespace hamr::server::experiment
