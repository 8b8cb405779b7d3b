#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>
#include <tl/expected.hpp>

#include "rcss/side.hpp"
#include "server/api/api_error.hpp"
#include "server/api/team_catalog.hpp"
#include "server/match/match_config.hpp"

namespace hamr::server::experiment {

// Which side the studied team plays in each game.
enum class SidePolicy {
  Alternate,  // even games on the left, odd ones on the right
  Left,
  Right,
};

// A task injected into the studied team's robots at `cycle`: a POST
// /matches/{id}/tasks body without side or robot (the studied team's side
// is the game's), validated as that route validates one.
struct TaskFault {
  int cycle = 0;
  nlohmann::json body;
};

// `count` robots of the studied team killed at `cycle` (and left dead):
// `robots` (unums) when given, else drawn from 2..players with the game's
// seed (kill_targets).
struct KillFault {
  int cycle = 0;
  int count = 0;
  std::vector<int> robots;
};

// What an arm does to its studied team during each game (robustness).
struct Faults {
  std::optional<TaskFault> task;
  std::optional<KillFault> kill;
};

inline constexpr int kMaxFaultCycle = 100000;

// One arm of a plan: a match configuration played `games` times. `config`
// is validated as POST /matches validates a body; its seed is unused (each
// game derives its own), its left and right are the plan's as written (the
// runner swaps them for games the studied team plays on the other side).
struct PlanArm {
  std::string name;
  int games = 1;
  match::MatchConfig config;
  Faults faults;
};

// A validated experiment plan (docs/experiments.md), overrides applied.
struct Plan {
  std::string name;
  std::string studied;  // the studied team's name, a team of every arm
  std::uint32_t seed = 0;
  SidePolicy sides = SidePolicy::Alternate;
  int parallel = 1;
  std::vector<PlanArm> arms;
};

inline constexpr int kMaxGamesPerArm = 1000;
inline constexpr int kMaxArms = 64;
inline constexpr int kMaxParallel = 16;

// The `parallel` of a plan that names none on a machine of `cores` cores
// (std::thread::hardware_concurrency(), 0 when unknown): a game keeps about
// two cores busy (hamr-sim and 2 x 11 robots), so half of them, within
// 1..kMaxParallel.
[[nodiscard]] int default_parallel(unsigned cores);

// One game of a plan: which arm, its index in the arm, its derived seed and
// the side its studied team plays.
struct GameSpec {
  int arm = 0;
  int game = 0;
  std::uint32_t seed = 0;
  rcss::Side studied_side = rcss::Side::Left;
};

// Validates a POST /experiments body: {"plan": NAME | DOCUMENT, "games",
// "half_time", "parallel", "seed"} (overrides optional, games and half_time
// applied to every arm), or a plan document by itself. `default_seed` and
// `default_parallel` fill a document that names none. Every problem is one
// detail of a 400 request.invalid, with the arms' match errors under
// `plan.arms[i].` (or `arms[i].` for a document given by itself). An arm's
// side may name a team of `teams` ({"team": "helios"}); the plan keeps its
// spec inline. Never throws.
[[nodiscard]] tl::expected<Plan, api::ApiError> parse_experiment_request(
    const nlohmann::json& body, std::uint32_t default_seed, int default_parallel,
    const api::TeamCatalog& teams = api::TeamCatalog::none());

// Validates a plan document (the shape plan_to_json writes); `prefix` is
// the dotted path of its errors ("plan", or "" at the top).
[[nodiscard]] tl::expected<Plan, api::ApiError> parse_plan_document(
    const nlohmann::json& document, std::string_view prefix, std::uint32_t default_seed,
    int default_parallel, const api::TeamCatalog& teams = api::TeamCatalog::none());

// The normalised plan document: every field, each arm's match as the
// normalised create body without a seed. parse_plan_document reads it back
// to the same plan.
[[nodiscard]] nlohmann::json plan_to_json(const Plan& plan);

// The names of the ready-made plans, and a plan's document (nullopt for an
// unknown name).
[[nodiscard]] std::vector<std::string> ready_made_plan_names();
[[nodiscard]] std::optional<nlohmann::json> ready_made_plan(std::string_view name);

// A game's seed: SplitMix64 of (experiment seed, arm, game), reduced to
// 0..2147483647. Deterministic, so a game played again gets its seed back.
[[nodiscard]] std::uint32_t game_seed(std::uint32_t experiment_seed, int arm, int game);

// Every game of the plan, arm by arm, with its seed and studied side.
[[nodiscard]] std::vector<GameSpec> plan_games(const Plan& plan);

// The match configuration of one game: its arm's, with the game's seed and
// the studied team on its side.
[[nodiscard]] match::MatchConfig game_config(const Plan& plan, const GameSpec& game);

// The unums of the studied team's robots game `game` kills: the arm's
// list, or its count drawn without repeats from 2..players (the goalie is
// never drawn) by std::mt19937 seeded with the game's seed. Empty without a
// kill fault.
[[nodiscard]] std::vector<int> kill_targets(const Plan& plan, const GameSpec& game);

// "alternate", "left", "right".
[[nodiscard]] const char* to_string(SidePolicy policy);

}  // namespace hamr::server::experiment
