#include "server/app/run_shard.hpp"

#include <CLI/CLI.hpp>
#include <SQLiteCpp/Database.h>
#include <fmt/format.h>
#include <signal.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iterator>
#include <system_error>

#include "server/app/manager.hpp"
#include "server/experiment/bundle_manifest.hpp"
#include "server/experiment/plan.hpp"
#include "server/experiment/shard.hpp"
#include "server/net/event_hub.hpp"
#include "server/store/migrations.hpp"

namespace hamr::server::app {

using nlohmann::json;

namespace {

// Whether a plan request fixes its seed (top level or in its document):
// without one each shard would draw its own and play other games.
bool names_seed(const json& body) {
  if (body.contains("seed")) {
    return true;
  }
  const auto plan = body.find("plan");
  return plan != body.end() && plan->is_object() && plan->contains("seed");
}

void print_plan_error(const api::ApiError& error) {
  std::fprintf(stderr, "hamr-manager run-shard: %s\n", error.message.c_str());
  for (const auto& detail : error.details) {
    std::fprintf(stderr, "  %s: %s\n", detail.field.c_str(), detail.message.c_str());
  }
}

tl::expected<experiment::Plan, int> read_plan(const std::filesystem::path& file,
                                              const api::TeamCatalog& teams) {
  std::ifstream in(file);
  if (!in) {
    std::fprintf(stderr, "hamr-manager run-shard: --plan %s cannot be read\n", file.c_str());
    return tl::make_unexpected(2);
  }
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const json body = json::parse(text, nullptr, false);
  if (!body.is_object()) {
    std::fprintf(stderr, "hamr-manager run-shard: --plan %s is not a JSON object\n",
                 file.c_str());
    return tl::make_unexpected(2);
  }
  if (!names_seed(body)) {
    std::fprintf(stderr,
                 "hamr-manager run-shard: --plan %s names no seed: every shard must derive the "
                 "same game seeds, so the plan must fix \"seed\"\n",
                 file.c_str());
    return tl::make_unexpected(2);
  }
  auto plan = experiment::parse_experiment_request(body, 0, 1, teams);
  if (!plan) {
    print_plan_error(plan.error());
    return tl::make_unexpected(2);
  }
  return std::move(*plan);
}

// SQLite's WAL files folded back into the database, so the bundle is one
// file that can be copied alone.
void fold_wal(const std::filesystem::path& database) {
  try {
    SQLite::Database db(database.string(), SQLite::OPEN_READWRITE);
    db.exec("PRAGMA journal_mode=DELETE");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hamr-manager run-shard: %s keeps its WAL file: %s\n", database.c_str(),
                 e.what());
  }
}

}  // namespace

std::uint16_t default_shard_port_base(int shard, int port_blocks) {
  constexpr int kFirst = 6000;
  const int span = 3 * port_blocks;
  const int ranges = std::max(1, (65535 - kFirst + 1) / span);
  return static_cast<std::uint16_t>(kFirst + (shard % ranges) * span);
}

tl::expected<ShardOptions, ExitRequest> parse_shard_options(int argc, char** argv) {
  ShardOptions options;
  CLI::App cli{
      "hamr-manager run-shard: plays one shard of an experiment plan headless (no HTTP) and "
      "writes its result bundle (docs/bundles.md)"};
  std::string plan, out, sim, agent, teams_file;
  cli.add_option("--plan", plan, "the plan: a plan document or a POST /experiments body; it "
                                 "must name its seed")
      ->required();
  cli.add_option("--shard", options.shard, "this shard's index, 0..N-1")
      ->required()
      ->check(CLI::NonNegativeNumber);
  cli.add_option("--of", options.of, "the number of shards N")
      ->required()
      ->check(CLI::Range(1, experiment::kMaxArms * experiment::kMaxGamesPerArm));
  cli.add_option("--out", out, "the bundle directory (created; must not hold a bundle)")
      ->required();
  cli.add_option("--sim", sim, "hamr-sim binary");
  cli.add_option("--agent", agent, "hamr-agent binary");
  cli.add_option("--teams", teams_file,
                 "JSON file of named teams (name -> team spec) that the plan's sides may name, "
                 "as hamr-manager --teams; see docs/opponents.md");
  auto* port_base = cli.add_option(
      "--port-base", options.port_base,
      "first UDP port leased to matches (default: 6000 + shard x 3 x port blocks, so shards on "
      "one node lease apart)");
  cli.add_option("--port-blocks", options.port_blocks, "blocks of three UDP ports to lease")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return tl::make_unexpected(ExitRequest{cli.exit(error)});
  }
  if (options.shard >= options.of) {
    std::fprintf(stderr, "--shard %d: must be below --of %d\n", options.shard, options.of);
    return tl::make_unexpected(ExitRequest{2});
  }
  auto teams = read_teams_option(teams_file);
  if (!teams) {
    return tl::make_unexpected(teams.error());
  }
  options.teams = std::move(*teams);
  auto programs = resolve_programs(sim, agent);
  if (!programs) {
    std::fprintf(stderr, "%s\n", programs.error().c_str());
    return tl::make_unexpected(ExitRequest{2});
  }
  options.sim_path = programs->sim;
  options.agent_path = programs->agent;
  options.loopback_bind = programs->loopback_bind;
  if (port_base->count() == 0) {
    options.port_base = default_shard_port_base(options.shard, options.port_blocks);
  }
  options.plan_file = plan;
  std::error_code error;
  options.out = std::filesystem::absolute(out, error);
  if (error) {
    options.out = out;
  }
  return options;
}

int run_shard(const ShardOptions& options) {
  auto plan = read_plan(options.plan_file, options.teams);
  if (!plan) {
    return plan.error();
  }
  const auto database = options.out / experiment::kBundleDatabase;
  std::error_code error;
  std::filesystem::create_directories(options.out, error);
  if (error) {
    std::fprintf(stderr, "hamr-manager run-shard: cannot create %s: %s\n", options.out.c_str(),
                 error.message().c_str());
    return 2;
  }
  if (std::filesystem::exists(database, error) ||
      std::filesystem::exists(options.out / experiment::kBundleManifest, error)) {
    std::fprintf(stderr,
                 "hamr-manager run-shard: %s already holds a bundle; remove it (or choose "
                 "another --out) to play the shard again\n",
                 options.out.c_str());
    return 2;
  }
  const auto games = experiment::shard_games(*plan, options.shard, options.of);
  experiment::BundleManifest manifest;
  manifest.plan_name = plan->name;
  manifest.plan_digest = experiment::plan_digest(*plan);
  manifest.shard = options.shard;
  manifest.of = options.of;
  for (const auto& game : games) {
    manifest.games.emplace_back(game.arm, game.game);
  }
  manifest.schema_version = store::latest_schema_version();
  manifest.program_version = experiment::program_version();

  int finished = 0;
  int total = static_cast<int>(games.size());
  {
    net::EventHub hub;
    ManagerOptions manager_options;
    manager_options.db_path = database.string();
    manager_options.data_dir = options.out;
    manager_options.sim_path = options.sim_path;
    manager_options.agent_path = options.agent_path;
    manager_options.loopback_bind = options.loopback_bind;
    manager_options.port_base = options.port_base;
    manager_options.port_blocks = options.port_blocks;
    manager_options.teams = options.teams;
    auto manager = Manager::open(manager_options, hub);
    if (!manager) {
      std::fprintf(stderr, "hamr-manager run-shard: %s\n", manager.error().c_str());
      return 1;
    }
    auto& experiments = (*manager)->experiment_runner();
    auto id = experiments.run_games(*plan, games);
    if (!id) {
      std::fprintf(stderr, "hamr-manager run-shard: %s\n", id.error().message.c_str());
      return 1;
    }
    std::printf("shard %d of %d: %d games of plan %s (%s)\n", options.shard, options.of, total,
                plan->name.c_str(), manifest.plan_digest.c_str());
    std::fflush(stdout);

    // Waits for the experiment's end, half a second at a time, taking the
    // stop signals (blocked in every thread) on the way.
    sigset_t stop;
    sigemptyset(&stop);
    sigaddset(&stop, SIGINT);
    sigaddset(&stop, SIGTERM);
    const timespec half_second{0, 500'000'000};
    int over_shown = -1;
    json object;
    while (true) {
      if (sigtimedwait(&stop, nullptr, &half_second) > 0) {
        std::fprintf(stderr,
                     "hamr-manager run-shard: stopped by a signal; %s holds no manifest (the "
                     "shard is incomplete)\n",
                     options.out.c_str());
        (*manager)->shutdown();
        return 130;
      }
      auto current = experiments.experiment(*id);
      if (!current) {
        std::fprintf(stderr, "hamr-manager run-shard: %s\n", current.error().message.c_str());
        (*manager)->shutdown();
        return 1;
      }
      object = std::move(*current);
      const json& progress = object["progress"];
      const int over = progress.value("finished", 0) + progress.value("failed", 0) +
                       progress.value("stopped", 0);
      if (over != over_shown) {
        std::printf("shard %d of %d: %d of %d games over\n", options.shard, options.of, over,
                    total);
        std::fflush(stdout);
        over_shown = over;
      }
      if (object.value("status", "") != "running") {
        break;
      }
    }
    finished = object["progress"].value("finished", 0);
    (*manager)->shutdown();
  }
  fold_wal(database);
  if (auto written = experiment::write_manifest(options.out, manifest); !written) {
    std::fprintf(stderr, "hamr-manager run-shard: %s\n", written.error().c_str());
    return 1;
  }
  std::printf("shard %d of %d: %d of %d games finished; bundle %s\n", options.shard, options.of,
              finished, total, options.out.c_str());
  return finished == total ? 0 : 1;
}

}  // namespace hamr::server::app
