#pragma once

#include <cstdint>
#include <filesystem>

#include <tl/expected.hpp>

#include "server/api/team_catalog.hpp"
#include "server/app/app_options.hpp"

namespace hamr::server::app {

// `hamr-manager run-shard` (docs/bundles.md): plays one shard of an
// experiment plan headless — no HTTP, the embedded simulator, the manager's
// own runner — into a result bundle directory.
struct ShardOptions {
  // A plan document, or a POST /experiments body ({"plan": NAME | DOCUMENT,
  // overrides}); it must name its seed, so every shard derives the same
  // game seeds.
  std::filesystem::path plan_file;
  int shard = 0;
  int of = 1;
  // The bundle directory: created, and refused when it already holds a
  // bundle.
  std::filesystem::path out;
  std::filesystem::path sim_path;
  std::filesystem::path agent_path;
  // The rcssserver loopback preload library (Programs::loopback_bind).
  std::filesystem::path loopback_bind;
  std::uint16_t port_base = 6000;
  int port_blocks = 32;
  // The named teams of --teams FILE (docs/opponents.md), read as the
  // manager's --teams: a plan's {"team": NAME} sides are looked up here.
  api::TeamCatalog teams;
};

// The first UDP port of shard `shard`'s matches when --port-base is not
// given: 6000 + shard x 3 x port_blocks (wrapping before 65536), so the
// shards of one array on one node lease disjoint ranges — two processes
// probing one free range at the same moment could both take it.
[[nodiscard]] std::uint16_t default_shard_port_base(int shard, int port_blocks);

// Parses `run-shard`'s own argv (argv[0] is "run-shard"); defaults as
// parse_app_options'. Never throws.
[[nodiscard]] tl::expected<ShardOptions, ExitRequest> parse_shard_options(int argc, char** argv);

// Plays the shard and writes its bundle: exit status 0 when every game of
// the shard finished, 1 when some failed (the bundle is written and
// importable all the same) or the shard could not run (a message on
// stderr), 2 for a bad plan or directory, 130 after SIGINT/SIGTERM (no
// manifest: the bundle is incomplete). The stop signals must be blocked
// (block_stop_signals()).
[[nodiscard]] int run_shard(const ShardOptions& options);

}  // namespace hamr::server::app
