// hamr-manager run-shard's command line (docs/bundles.md): what it needs,
// what it refuses, and the port ranges shards lease apart by default.
#include "server/app/app_options.hpp"
#include "server/app/run_shard.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace hamr::server::app {
namespace {

tl::expected<ShardOptions, ExitRequest> parse(std::vector<std::string> args) {
  args.insert(args.begin(), "run-shard");
  std::vector<char*> argv;
  for (auto& arg : args) {
    argv.push_back(arg.data());
  }
  return parse_shard_options(static_cast<int>(argv.size()), argv.data());
}

const std::vector<std::string> kPrograms = {"--sim", "/bin/sh", "--agent", "/bin/sh"};

std::vector<std::string> with_programs(std::vector<std::string> args) {
  args.insert(args.end(), kPrograms.begin(), kPrograms.end());
  return args;
}

TEST(RunShardOptionsTest, TakesThePlanTheShardAndTheBundleDirectory) {
  const auto options = parse(with_programs(
      {"--plan", "plan.json", "--shard", "2", "--of", "4", "--out", "bundles/shard-2"}));
  ASSERT_TRUE(options);
  EXPECT_EQ(options->plan_file, std::filesystem::path("plan.json"));
  EXPECT_EQ(options->shard, 2);
  EXPECT_EQ(options->of, 4);
  EXPECT_EQ(options->out, std::filesystem::current_path() / "bundles/shard-2");
  EXPECT_EQ(options->sim_path, std::filesystem::path("/bin/sh"));
  // rcssserver's loopback library goes with a shard as with the manager.
  const auto programs = resolve_programs("/bin/sh", "/bin/sh");
  ASSERT_TRUE(programs);
  EXPECT_FALSE(options->loopback_bind.empty());
  EXPECT_EQ(options->loopback_bind, programs->loopback_bind);
  // Shard 2 of an array on one node: its own range of 32 blocks.
  EXPECT_EQ(options->port_base, 6000 + 2 * 96);
  const auto given = parse(with_programs({"--plan", "p", "--shard", "2", "--of", "4", "--out",
                                          "o", "--port-base", "7000", "--port-blocks", "4"}));
  ASSERT_TRUE(given);
  EXPECT_EQ(given->port_base, 7000);
  EXPECT_EQ(given->port_blocks, 4);
}

TEST(RunShardOptionsTest, RefusesAShardOutsideNAndMissingOptions) {
  EXPECT_EQ(parse(with_programs({"--plan", "p", "--shard", "4", "--of", "4", "--out", "o"}))
                .error()
                .code,
            2);
  EXPECT_NE(parse(with_programs({"--plan", "p", "--shard", "0", "--of", "0", "--out", "o"}))
                .error()
                .code,
            0);
  EXPECT_NE(parse(with_programs({"--plan", "p", "--of", "4", "--out", "o"})).error().code, 0);
  EXPECT_NE(parse(with_programs({"--shard", "0", "--of", "4", "--out", "o"})).error().code, 0);
  EXPECT_EQ(parse({"--plan", "p", "--shard", "0", "--of", "1", "--out", "o", "--sim",
                   "no-such-hamr-sim", "--agent", "/bin/sh"})
                .error()
                .code,
            2);
}

// --teams is read as hamr-manager's: its named teams for the plan's sides,
// and a file that cannot be read or holds a bad entry is exit 2.
TEST(RunShardOptionsTest, ReadsTheTeamsFileAsTheManagerDoes) {
  const auto folder = std::filesystem::temp_directory_path() /
                      ("hamr-run-shard-teams-" + std::to_string(::getpid()));
  std::filesystem::create_directories(folder);
  const auto good = folder / "teams.json";
  std::ofstream(good) << R"({"helios": {"kind": "command", "name": "HELIOS",
                              "argv": ["/opt/helios/start.sh", "-p", "{port}"]}})";
  const auto bad = folder / "bad.json";
  std::ofstream(bad) << R"({"helios": {"kind": "command", "argv": ["start.sh"]}})";
  const std::vector<std::string> shard = {"--plan", "p", "--shard", "0", "--of", "1", "--out", "o"};

  auto with_good = with_programs(shard);
  with_good.insert(with_good.end(), {"--teams", good.string()});
  const auto options = parse(with_good);
  ASSERT_TRUE(options);
  EXPECT_EQ(options->teams.names(), std::vector<std::string>{"helios"});
  ASSERT_NE(options->teams.find("helios"), nullptr);
  EXPECT_TRUE(parse(with_programs(shard))->teams.empty());

  auto with_bad = with_programs(shard);
  with_bad.insert(with_bad.end(), {"--teams", bad.string()});
  EXPECT_EQ(parse(with_bad).error().code, 2);
  auto with_missing = with_programs(shard);
  with_missing.insert(with_missing.end(), {"--teams", (folder / "none.json").string()});
  EXPECT_EQ(parse(with_missing).error().code, 2);
  std::filesystem::remove_all(folder);
}

TEST(RunShardOptionsTest, DefaultPortRangesOfShardsAreDisjointAndFitUdp) {
  for (const int blocks : {1, 32, 1000}) {
    for (int shard = 0; shard < 2000; ++shard) {
      const int base = default_shard_port_base(shard, blocks);
      EXPECT_GE(base, 6000);
      EXPECT_LE(base + 3 * blocks - 1, 65535) << shard << " " << blocks;
    }
    // Neighbours never overlap.
    EXPECT_EQ(default_shard_port_base(1, blocks) - default_shard_port_base(0, blocks), 3 * blocks);
  }
}

}  // namespace
}  // namespace hamr::server::app
