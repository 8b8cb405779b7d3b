#include "server/experiment/bundle_manifest.hpp"

#include <fmt/format.h>

#include <boost/uuid/detail/sha1.hpp>

#include <fstream>
#include <iterator>
#include <system_error>

namespace hamr::server::experiment {

using nlohmann::json;

namespace {

std::string sha1_hex(const std::string& text) {
  boost::uuids::detail::sha1 hash;
  hash.process_bytes(text.data(), text.size());
  boost::uuids::detail::sha1::digest_type digest;
  hash.get_digest(digest);
  std::string hex;
  for (const unsigned word : digest) {
    hex += fmt::format("{:08x}", word);
  }
  return hex;
}

// The integer field `name` of `document` in [low, high], else why not.
tl::expected<int, std::string> manifest_int(const json& document, const char* name, int low,
                                            int high) {
  const auto found = document.find(name);
  if (found == document.end() || !found->is_number_integer()) {
    return tl::make_unexpected(fmt::format("manifest: {} must be an integer", name));
  }
  const auto value = found->get<long long>();
  if (value < low || value > high) {
    return tl::make_unexpected(fmt::format("manifest: {} must be in {}..{}", name, low, high));
  }
  return static_cast<int>(value);
}

tl::expected<std::string, std::string> manifest_string(const json& document, const char* name) {
  const auto found = document.find(name);
  if (found == document.end() || !found->is_string()) {
    return tl::make_unexpected(fmt::format("manifest: {} must be a string", name));
  }
  return found->get<std::string>();
}

}  // namespace

const char* program_version() { return HAMR_PROGRAM_VERSION; }

std::string plan_digest(const json& document) {
  json games_only = document;
  if (games_only.is_object()) {
    games_only.erase("parallel");
  }
  return "sha1:" + sha1_hex(games_only.dump());
}

std::string plan_digest(const Plan& plan) { return plan_digest(plan_to_json(plan)); }

json to_json(const BundleManifest& manifest) {
  json games = json::array();
  for (const auto& [arm, game] : manifest.games) {
    games.push_back({{"arm", arm}, {"game", game}});
  }
  return {{"format", manifest.format},
          {"plan_name", manifest.plan_name},
          {"plan_digest", manifest.plan_digest},
          {"shard", manifest.shard},
          {"of", manifest.of},
          {"games", std::move(games)},
          {"schema_version", manifest.schema_version},
          {"program_version", manifest.program_version}};
}

tl::expected<BundleManifest, std::string> parse_manifest(const json& document) {
  if (!document.is_object()) {
    return tl::make_unexpected(std::string("manifest: not a JSON object"));
  }
  BundleManifest manifest;
  auto format = manifest_int(document, "format", 1, 1000);
  if (!format) {
    return tl::make_unexpected(format.error());
  }
  if (*format != kBundleFormat) {
    return tl::make_unexpected(fmt::format(
        "manifest: format {} is not this manager's bundle format {}", *format, kBundleFormat));
  }
  auto of = manifest_int(document, "of", 1, kMaxArms * kMaxGamesPerArm);
  auto shard = manifest_int(document, "shard", 0, kMaxArms * kMaxGamesPerArm);
  auto schema = manifest_int(document, "schema_version", 0, 1000000);
  auto name = manifest_string(document, "plan_name");
  auto digest = manifest_string(document, "plan_digest");
  auto version = manifest_string(document, "program_version");
  for (const auto* error : {of ? nullptr : &of.error(), shard ? nullptr : &shard.error(),
                            schema ? nullptr : &schema.error(), name ? nullptr : &name.error(),
                            digest ? nullptr : &digest.error(),
                            version ? nullptr : &version.error()}) {
    if (error != nullptr) {
      return tl::make_unexpected(*error);
    }
  }
  if (*shard >= *of) {
    return tl::make_unexpected(fmt::format("manifest: shard {} is not below of {}", *shard, *of));
  }
  manifest.format = *format;
  manifest.of = *of;
  manifest.shard = *shard;
  manifest.schema_version = *schema;
  manifest.plan_name = std::move(*name);
  manifest.plan_digest = std::move(*digest);
  manifest.program_version = std::move(*version);
  const auto games = document.find("games");
  if (games == document.end() || !games->is_array()) {
    return tl::make_unexpected(std::string("manifest: games must be an array"));
  }
  for (const auto& game : *games) {
    if (!game.is_object()) {
      return tl::make_unexpected(std::string("manifest: each game must be {arm, game}"));
    }
    auto arm = manifest_int(game, "arm", 0, kMaxArms - 1);
    auto index = manifest_int(game, "game", 0, kMaxGamesPerArm - 1);
    if (!arm || !index) {
      return tl::make_unexpected(arm ? index.error() : arm.error());
    }
    manifest.games.emplace_back(*arm, *index);
  }
  return manifest;
}

tl::expected<BundleManifest, std::string> read_manifest(const std::filesystem::path& directory) {
  const auto path = directory / kBundleManifest;
  std::ifstream in(path);
  if (!in) {
    return tl::make_unexpected(fmt::format(
        "{} cannot be read (a shard that did not finish writes none)", path.string()));
  }
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const json document = json::parse(text, nullptr, false);
  if (document.is_discarded()) {
    return tl::make_unexpected(fmt::format("{} is not JSON", path.string()));
  }
  return parse_manifest(document);
}

tl::expected<void, std::string> write_manifest(const std::filesystem::path& directory,
                                               const BundleManifest& manifest) {
  const auto path = directory / kBundleManifest;
  const auto temporary = directory / (std::string(kBundleManifest) + ".tmp");
  {
    std::ofstream out(temporary, std::ios::trunc);
    out << to_json(manifest).dump(2) << '\n';
    if (!out.flush()) {
      return tl::make_unexpected(fmt::format("cannot write {}", temporary.string()));
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    return tl::make_unexpected(
        fmt::format("cannot rename {} to {}: {}", temporary.string(), path.string(),
                    error.message()));
  }
  return {};
}

}  // namespace hamr::server::experiment
