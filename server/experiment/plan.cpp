#include "server/experiment/plan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <utility>

#include "server/api/field_reader.hpp"
#include "server/api/match_request.hpp"
#include "server/api/task_request.hpp"

namespace hamr::server::experiment {

using nlohmann::json;
using api::ApiError;
using api::FieldError;
using api::FieldReader;

namespace {

constexpr std::string_view kNameRule = "must be 1-40 characters of [A-Za-z0-9_.+-]";

bool valid_name(std::string_view name) {
  if (name.empty() || name.size() > 40) {
    return false;
  }
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
           c == '_' || c == '.' || c == '+' || c == '-';
  });
}

std::string join(std::string_view prefix, std::string_view field) {
  if (prefix.empty()) {
    return std::string(field);
  }
  return field.empty() ? std::string(prefix) : fmt::format("{}.{}", prefix, field);
}

json team(std::string_view name, std::string_view architecture) {
  return {{"name", name}, {"architecture", architecture}};
}

json lma(std::vector<std::string> layers) {
  json spec = team("LMA", "lma");
  spec["options"] = {{"comm_layers", std::move(layers)}};
  return spec;
}

json arm(std::string_view name, json left, json right) {
  return {{"name", name},
          {"games", 30},
          {"server", {{"half_time", 300}}},
          {"left", std::move(left)},
          {"right", std::move(right)}};
}

// The null experiment: HAMR against itself; its mean goal differential
// must not differ from 0.
json aa_plan() {
  return {{"name", "aa"},
          {"studied", "HAMR"},
          {"sides", "alternate"},
          {"arms", json::array({arm("hamr-vs-hamr", team("HAMR", "hamr"), team("HAMR-B", "hamr"))})}};
}

// Chapter V of the thesis: HAMR against the Layered Multirobot Architecture
// in the seven communication configurations of Table 5.2 (the LMA layers
// that talk), then against the reactive base team.
json thesis_ch5_plan() {
  const json hamr = team("HAMR", "hamr");
  json arms = json::array();
  arms.push_back(arm("lma-all", hamr, lma({"controller", "sequencer", "deliberator"})));
  arms.push_back(arm("lma-deliberator", hamr, lma({"deliberator"})));
  arms.push_back(arm("lma-sequencer", hamr, lma({"sequencer"})));
  arms.push_back(arm("lma-controller", hamr, lma({"controller"})));
  arms.push_back(arm("lma-cont+seq", hamr, lma({"controller", "sequencer"})));
  arms.push_back(arm("lma-cont+del", hamr, lma({"controller", "deliberator"})));
  arms.push_back(arm("lma-seq+del", hamr, lma({"sequencer", "deliberator"})));
  arms.push_back(arm("reactive", hamr, team("Reactive", "reactive")));
  return {{"name", "thesis-ch5"}, {"studied", "HAMR"}, {"sides", "alternate"}, {"arms", arms}};
}

// The use the product was asked for: for each architecture, k = 0..4
// robots of the studied team killed at cycle 1000 (drawn with the game's
// seed; they stay dead), a mark task injected at cycle 900, against the
// reactive team.
json robustness_plan() {
  json arms = json::array();
  for (const char* architecture : {"hamr", "lma"}) {
    for (int k = 0; k <= 4; ++k) {
      json one = arm(fmt::format("{}-k{}", architecture, k), team("Studied", architecture),
                     team("Reactive", "reactive"));
      one["faults"] = {{"task", {{"cycle", 900}, {"kind", "mark"}, {"params", {{"unum", 9}}}}},
                       {"kill", {{"cycle", 1000}, {"count", k}}}};
      arms.push_back(std::move(one));
    }
  }
  return {{"name", "robustness"}, {"studied", "Studied"}, {"sides", "alternate"}, {"arms", arms}};
}

std::optional<SidePolicy> side_policy_from_string(std::string_view text) {
  if (text == "alternate") return SidePolicy::Alternate;
  if (text == "left") return SidePolicy::Left;
  if (text == "right") return SidePolicy::Right;
  return std::nullopt;
}

// The faults of an arm (`object` is its "faults"); their fit to the studied
// team's size is parse_plan_document's to check.
void parse_faults(const json& object, const std::string& prefix, Faults& out,
                  std::vector<FieldError>& errors) {
  if (!object.is_object()) {
    errors.push_back({prefix, fmt::format("must be an object, not {}", object.type_name())});
    return;
  }
  FieldReader reader(object, prefix, errors);
  reader.reject_unknown({"task", "kill"});
  if (const json* task = reader.object("task")) {
    FieldReader task_reader(*task, reader.path("task"), errors);
    TaskFault fault;
    if (!task_reader.has("cycle")) {
      task_reader.fail("cycle", "required: when the task is injected");
    } else if (auto cycle = task_reader.integer("cycle", 0, kMaxFaultCycle)) {
      fault.cycle = static_cast<int>(*cycle);
    }
    json body = *task;
    body.erase("cycle");
    for (const char* owned : {"side", "robot"}) {
      if (body.contains(owned)) {
        task_reader.fail(owned, "is the studied team's, chosen per game");
        body.erase(owned);
      }
    }
    json checked = body;
    checked["side"] = "left";
    if (auto parsed = api::parse_task_request(checked); !parsed) {
      for (const auto& detail : parsed.error().details) {
        errors.push_back({join(reader.path("task"), detail.field), detail.message});
      }
    }
    fault.body = std::move(body);
    out.task = std::move(fault);
  }
  if (const json* kill = reader.object("kill")) {
    FieldReader kill_reader(*kill, reader.path("kill"), errors);
    kill_reader.reject_unknown({"cycle", "count", "robots"});
    KillFault fault;
    if (!kill_reader.has("cycle")) {
      kill_reader.fail("cycle", "required: when the robots are killed");
    } else if (auto cycle = kill_reader.integer("cycle", 0, kMaxFaultCycle)) {
      fault.cycle = static_cast<int>(*cycle);
    }
    if (!kill_reader.has("count")) {
      kill_reader.fail("count", "required: how many robots are killed");
    } else if (auto count = kill_reader.integer("count", 0, 10)) {
      fault.count = static_cast<int>(*count);
    }
    if (const json* robots = kill_reader.array("robots")) {
      bool ok = robots->size() == static_cast<std::size_t>(fault.count);
      for (const auto& robot : *robots) {
        const int unum = robot.is_number_integer() ? robot.get<int>() : 0;
        ok = ok && unum >= 1 && unum <= 11 &&
             std::find(fault.robots.begin(), fault.robots.end(), unum) == fault.robots.end();
        fault.robots.push_back(unum);
      }
      if (!ok) {
        kill_reader.fail("robots", "must list `count` different unums of the studied team");
      }
    }
    out.kill = std::move(fault);
  }
  if (out.task && out.kill && out.task->cycle >= out.kill->cycle) {
    reader.fail("task.cycle", "must come before kill.cycle");
  }
}

json faults_json(const Faults& faults) {
  json object = json::object();
  if (faults.task) {
    object["task"] = faults.task->body;
    object["task"]["cycle"] = faults.task->cycle;
  }
  if (faults.kill) {
    object["kill"] = {{"cycle", faults.kill->cycle}, {"count", faults.kill->count}};
    if (!faults.kill->robots.empty()) {
      object["kill"]["robots"] = faults.kill->robots;
    }
  }
  return object;
}

// Parses arm `index` of a document into `out`; errors under `prefix`.
void parse_arm(const json& object, const std::string& prefix, int index,
               const api::TeamCatalog& teams, PlanArm& out, std::vector<FieldError>& errors) {
  FieldReader reader(object, prefix, errors);
  if (!object.is_object()) {
    errors.push_back({prefix, fmt::format("must be an object, not {}", object.type_name())});
    return;
  }
  out.name = fmt::format("arm-{}", index);
  if (auto name = reader.string("name")) {
    if (valid_name(*name)) {
      out.name = *name;
    } else {
      reader.fail("name", std::string(kNameRule));
    }
  }
  if (!reader.has("games")) {
    reader.fail("games", "required: how many games the arm plays");
  } else if (auto games = reader.integer("games", 1, kMaxGamesPerArm)) {
    out.games = static_cast<int>(*games);
  }
  json body = object;
  body.erase("name");
  body.erase("games");
  body.erase("faults");
  if (const auto server = body.find("server");
      server != body.end() && server->is_object() && server->contains("seed")) {
    errors.push_back({join(prefix, "server.seed"),
                      "is derived for each game from the experiment's seed"});
    server->erase("seed");
  }
  auto config = api::parse_match_request(body, 0, teams);
  if (!config) {
    for (const auto& detail : config.error().details) {
      errors.push_back({join(prefix, detail.field), detail.message});
    }
  } else {
    out.config = std::move(*config);
  }
  if (const auto faults = object.find("faults"); faults != object.end() && !faults->is_null()) {
    // The studied team is known once every arm parsed: its size is checked
    // in parse_plan_document.
    parse_faults(*faults, join(prefix, "faults"), out.faults, errors);
  }
}

json config_without_seed(const match::MatchConfig& config) {
  json body = api::config_to_json(config);
  body["server"].erase("seed");
  return body;
}

}  // namespace

std::vector<int> kill_targets(const Plan& plan, const GameSpec& game) {
  const PlanArm& arm = plan.arms.at(game.arm);
  if (!arm.faults.kill || arm.faults.kill->count == 0) {
    return {};
  }
  if (!arm.faults.kill->robots.empty()) {
    return arm.faults.kill->robots;
  }
  const auto& config = arm.config;
  const int players =
      (config.left.name == plan.studied ? config.left : config.right).players;
  std::vector<int> unums(static_cast<std::size_t>(std::max(players - 1, 0)));
  std::iota(unums.begin(), unums.end(), 2);
  std::mt19937 rng(game.seed);
  std::shuffle(unums.begin(), unums.end(), rng);
  unums.resize(std::min<std::size_t>(unums.size(), static_cast<std::size_t>(arm.faults.kill->count)));
  return unums;
}

int default_parallel(unsigned cores) {
  return static_cast<int>(std::clamp(cores / 2, 1U, static_cast<unsigned>(kMaxParallel)));
}

const char* to_string(SidePolicy policy) {
  switch (policy) {
    case SidePolicy::Alternate:
      return "alternate";
    case SidePolicy::Left:
      return "left";
    case SidePolicy::Right:
      return "right";
  }
  return "alternate";
}

std::vector<std::string> ready_made_plan_names() { return {"aa", "robustness", "thesis-ch5"}; }

std::optional<json> ready_made_plan(std::string_view name) {
  if (name == "aa") {
    return aa_plan();
  }
  if (name == "thesis-ch5") {
    return thesis_ch5_plan();
  }
  if (name == "robustness") {
    return robustness_plan();
  }
  return std::nullopt;
}

std::uint32_t game_seed(std::uint32_t experiment_seed, int arm, int game) {
  // SplitMix64's finaliser over the three inputs packed into one word.
  std::uint64_t z = (static_cast<std::uint64_t>(experiment_seed) << 32) ^
                    (static_cast<std::uint64_t>(arm) << 16) ^ static_cast<std::uint64_t>(game);
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return static_cast<std::uint32_t>(z % (static_cast<std::uint64_t>(api::kMaxSeed) + 1));
}

std::vector<GameSpec> plan_games(const Plan& plan) {
  std::vector<GameSpec> games;
  for (int a = 0; a < static_cast<int>(plan.arms.size()); ++a) {
    for (int g = 0; g < plan.arms[a].games; ++g) {
      GameSpec spec{a, g, game_seed(plan.seed, a, g), rcss::Side::Left};
      switch (plan.sides) {
        case SidePolicy::Alternate:
          spec.studied_side = g % 2 == 0 ? rcss::Side::Left : rcss::Side::Right;
          break;
        case SidePolicy::Left:
          spec.studied_side = rcss::Side::Left;
          break;
        case SidePolicy::Right:
          spec.studied_side = rcss::Side::Right;
          break;
      }
      games.push_back(spec);
    }
  }
  return games;
}

match::MatchConfig game_config(const Plan& plan, const GameSpec& game) {
  match::MatchConfig config = plan.arms.at(game.arm).config;
  config.seed = game.seed;
  const bool studied_left = config.left.name == plan.studied;
  if (studied_left != (game.studied_side == rcss::Side::Left)) {
    std::swap(config.left, config.right);
  }
  return config;
}

json plan_to_json(const Plan& plan) {
  json arms = json::array();
  for (const auto& arm : plan.arms) {
    json object = config_without_seed(arm.config);
    object["name"] = arm.name;
    object["games"] = arm.games;
    if (arm.faults.task || arm.faults.kill) {
      object["faults"] = faults_json(arm.faults);
    }
    arms.push_back(std::move(object));
  }
  return {{"name", plan.name},       {"studied", plan.studied},   {"seed", plan.seed},
          {"sides", to_string(plan.sides)}, {"parallel", plan.parallel}, {"arms", std::move(arms)}};
}

tl::expected<Plan, ApiError> parse_plan_document(const json& document, std::string_view prefix,
                                                 std::uint32_t default_seed,
                                                 int default_parallel,
                                                 const api::TeamCatalog& teams) {
  std::vector<FieldError> errors;
  if (!document.is_object()) {
    errors.push_back({prefix.empty() ? std::string("body") : std::string(prefix),
                      fmt::format("must be a plan document (an object), not {}",
                                  document.type_name())});
    return tl::make_unexpected(ApiError::invalid(std::move(errors)));
  }
  FieldReader reader(document, std::string(prefix), errors);
  reader.reject_unknown({"name", "studied", "seed", "sides", "parallel", "arms"});
  Plan plan;
  plan.seed = default_seed;
  plan.parallel = default_parallel;
  if (auto name = reader.string("name")) {
    if (valid_name(*name)) {
      plan.name = *name;
    } else {
      reader.fail("name", std::string(kNameRule));
    }
  } else if (!reader.has("name")) {
    reader.fail("name", "required: the plan's name");
  }
  if (auto seed = reader.integer("seed", 0, api::kMaxSeed)) {
    plan.seed = static_cast<std::uint32_t>(*seed);
  }
  if (auto sides = reader.string("sides")) {
    if (auto policy = side_policy_from_string(*sides)) {
      plan.sides = *policy;
    } else {
      reader.fail("sides", "must be one of alternate, left, right");
    }
  }
  if (auto parallel = reader.integer("parallel", 1, kMaxParallel)) {
    plan.parallel = static_cast<int>(*parallel);
  }
  const auto studied = reader.string("studied");
  const json* arms = reader.array("arms");
  if (arms == nullptr) {
    if (!reader.has("arms")) {
      reader.fail("arms", "required: at least one arm");
    }
  } else if (arms->empty() || arms->size() > static_cast<std::size_t>(kMaxArms)) {
    reader.fail("arms", fmt::format("must hold 1 to {} arms", kMaxArms));
  } else {
    bool arms_valid = true;
    for (std::size_t i = 0; i < arms->size(); ++i) {
      const std::string arm_prefix = fmt::format("{}[{}]", reader.path("arms"), i);
      const std::size_t before = errors.size();
      PlanArm arm;
      parse_arm((*arms)[i], arm_prefix, static_cast<int>(i), teams, arm, errors);
      arms_valid = arms_valid && errors.size() == before;
      plan.arms.push_back(std::move(arm));
    }
    for (std::size_t i = 0; i < plan.arms.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        if (plan.arms[i].name == plan.arms[j].name) {
          errors.push_back({fmt::format("{}[{}].name", reader.path("arms"), i),
                            fmt::format("repeats arm {}'s name {}", j, plan.arms[i].name)});
        }
      }
    }
    if (arms_valid) {
      plan.studied = studied.value_or(plan.arms.front().config.left.name);
      for (std::size_t i = 0; i < plan.arms.size(); ++i) {
        const auto& config = plan.arms[i].config;
        if (config.left.name != plan.studied && config.right.name != plan.studied) {
          reader.fail("studied", fmt::format("{} is not a team of arm {} ({} vs {})",
                                             plan.studied, i, config.left.name,
                                             config.right.name));
          continue;
        }
        const auto& kill = plan.arms[i].faults.kill;
        const auto& studied_team = config.left.name == plan.studied ? config.left : config.right;
        const int players = studied_team.players;
        if (plan.arms[i].faults.task && studied_team.command) {
          errors.push_back({fmt::format("{}[{}].faults.task", reader.path("arms"), i),
                            fmt::format("the studied team {} is an external command: it takes "
                                        "no tasks",
                                        plan.studied)});
        }
        if (kill && (kill->count > players - 1 ||
                     std::any_of(kill->robots.begin(), kill->robots.end(),
                                 [players](int unum) { return unum > players; }))) {
          errors.push_back({fmt::format("{}[{}].faults.kill", reader.path("arms"), i),
                            fmt::format("kills more robots than the studied team's {} "
                                        "(goalie spared when drawn)",
                                        players)});
        }
      }
    }
  }
  if (!errors.empty()) {
    return tl::make_unexpected(ApiError::invalid(std::move(errors)));
  }
  return plan;
}

tl::expected<Plan, ApiError> parse_experiment_request(const json& body,
                                                      std::uint32_t default_seed,
                                                      int default_parallel,
                                                      const api::TeamCatalog& teams) {
  if (!body.is_object()) {
    return tl::make_unexpected(
        ApiError::invalid({{"body", fmt::format("must be an object, not {}", body.type_name())}}));
  }
  if (!body.contains("plan")) {
    return parse_plan_document(body, "", default_seed, default_parallel, teams);
  }
  std::vector<FieldError> errors;
  FieldReader reader(body, "", errors);
  reader.reject_unknown({"plan", "games", "half_time", "parallel", "seed"});
  const auto games = reader.integer("games", 1, kMaxGamesPerArm);
  const auto half_time = reader.integer("half_time", 1, api::kMaxHalfTime);
  const auto parallel = reader.integer("parallel", 1, kMaxParallel);
  const auto seed = reader.integer("seed", 0, api::kMaxSeed);
  std::optional<json> document;
  const json& plan = body["plan"];
  if (plan.is_string()) {
    document = ready_made_plan(plan.get<std::string>());
    if (!document) {
      std::string names;
      for (const auto& name : ready_made_plan_names()) {
        names += names.empty() ? name : ", " + name;
      }
      reader.fail("plan", fmt::format("unknown plan \"{}\": one of {}", plan.get<std::string>(),
                                      names));
    }
  } else if (plan.is_object()) {
    document = plan;
  } else {
    reader.fail("plan", fmt::format("must be a plan name or a plan document, not {}",
                                    plan.type_name()));
  }
  if (document) {
    // The overrides replace the document's fields, so its errors name them
    // only when they are its own.
    if (seed) {
      (*document)["seed"] = *seed;
    }
    if (parallel) {
      (*document)["parallel"] = *parallel;
    }
    if ((games || half_time) && document->contains("arms") && (*document)["arms"].is_array()) {
      for (auto& arm : (*document)["arms"]) {
        if (!arm.is_object()) {
          continue;
        }
        if (games) {
          arm["games"] = *games;
        }
        if (half_time) {
          if (!arm.contains("server") || arm["server"].is_null()) {
            arm["server"] = json::object();
          }
          if (arm["server"].is_object()) {
            arm["server"]["half_time"] = *half_time;
          }
        }
      }
    }
    auto parsed =
        parse_plan_document(*document, "plan", default_seed, default_parallel, teams);
    if (!parsed) {
      for (auto& detail : parsed.error().details) {
        errors.push_back(std::move(detail));
      }
    } else if (errors.empty()) {
      return parsed;
    }
  }
  return tl::make_unexpected(ApiError::invalid(std::move(errors)));
}

}  // namespace hamr::server::experiment
