#include "server/experiment/kill_summary.hpp"

#include <algorithm>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

namespace hamr::server::experiment {

namespace {

using nlohmann::json;

struct Pool {
  std::string architecture;
  int k = 0;
  json arms = json::array();
  std::vector<double> goal_diffs;
  std::vector<double> delays;
  long long injected = 0;
  long long completed = 0;
  long long not_reawarded = 0;
  // The studied team's messages summed over the pool's finished games
  // (each arm's per-game mean times its games), and those games.
  double sent = 0, heard = 0, blocked = 0;
  std::size_t message_games = 0;
};

// The architecture of the plan's studied team in `arm` (left or right by
// name; "hamr", the default architecture, when the spec names none).
std::string studied_architecture(const json& plan, const json& arm) {
  const std::string studied = plan.value("studied", "");
  for (const char* side : {"left", "right"}) {
    if (arm.contains(side) && arm[side].is_object() && arm[side].value("name", "") == studied) {
      return arm[side].value("architecture", "hamr");
    }
  }
  return "hamr";
}

json median(std::vector<double> values) {
  if (values.empty()) {
    return nullptr;
  }
  std::sort(values.begin(), values.end());
  const std::size_t mid = values.size() / 2;
  return values.size() % 2 == 1 ? values[mid] : (values[mid - 1] + values[mid]) / 2;
}

}  // namespace

json kill_summary(const json& plan, const json& arms) {
  std::vector<Pool> pools;
  const json& plan_arms = plan.value("arms", json::array());
  for (std::size_t a = 0; a < plan_arms.size() && a < arms.size(); ++a) {
    const json& arm = plan_arms[a];
    if (!arm.contains("faults") || !arm["faults"].contains("kill")) {
      continue;
    }
    const std::string architecture = studied_architecture(plan, arm);
    const int k = arm["faults"]["kill"].value("count", 0);
    auto pool = std::find_if(pools.begin(), pools.end(), [&](const Pool& p) {
      return p.architecture == architecture && p.k == k;
    });
    if (pool == pools.end()) {
      Pool fresh;
      fresh.architecture = architecture;
      fresh.k = k;
      pools.push_back(std::move(fresh));
      pool = std::prev(pools.end());
    }
    const json& report = arms[a];
    pool->arms.push_back(arm.value("name", ""));
    for (const auto& value : report.value("goal_diffs", json::array())) {
      pool->goal_diffs.push_back(value.get<double>());
    }
    const json& outcomes = report.value("outcomes", json::object());
    pool->injected += outcomes.value("tasks_injected", 0LL);
    pool->completed += outcomes.value("tasks_completed", 0LL);
    pool->not_reawarded += outcomes.value("kills_not_reawarded", 0LL);
    for (const auto& delay : outcomes.value("reawarded_after_cycles", json::array())) {
      pool->delays.push_back(delay.get<double>());
    }
    const json messages = outcomes.value("studied_messages_per_game", json::object());
    const std::size_t games = report.value("goal_diffs", json::array()).size();
    if (messages.is_object() && messages.value("sent", json()).is_number() && games > 0) {
      pool->sent += messages.value("sent", 0.0) * static_cast<double>(games);
      pool->heard += messages.value("heard", 0.0) * static_cast<double>(games);
      pool->blocked += messages.value("blocked", 0.0) * static_cast<double>(games);
      pool->message_games += games;
    }
  }
  // Architectures in the order first met, each one's k ascending.
  std::vector<std::string> order;
  for (const Pool& pool : pools) {
    if (std::find(order.begin(), order.end(), pool.architecture) == order.end()) {
      order.push_back(pool.architecture);
    }
  }
  std::stable_sort(pools.begin(), pools.end(), [&](const Pool& x, const Pool& y) {
    const auto rank = [&](const Pool& p) {
      return std::find(order.begin(), order.end(), p.architecture) - order.begin();
    };
    return rank(x) != rank(y) ? rank(x) < rank(y) : x.k < y.k;
  });
  json rows = json::array();
  for (Pool& pool : pools) {
    double sum = 0;
    for (const double value : pool.goal_diffs) {
      sum += value;
    }
    const auto n = pool.goal_diffs.size();
    rows.push_back(
        {{"architecture", pool.architecture},
         {"k", pool.k},
         {"arms", std::move(pool.arms)},
         {"n", n},
         {"mean_goal_diff", n > 0 ? json(sum / static_cast<double>(n)) : json(nullptr)},
         {"task_completion",
          pool.injected > 0
              ? json(static_cast<double>(pool.completed) / static_cast<double>(pool.injected))
              : json(nullptr)},
         {"median_reaward_cycles", median(std::move(pool.delays))},
         {"kills_not_reawarded", pool.not_reawarded},
         {"studied_messages_per_game",
          pool.message_games > 0
              ? json{{"sent", pool.sent / static_cast<double>(pool.message_games)},
                     {"heard", pool.heard / static_cast<double>(pool.message_games)},
                     {"blocked", pool.blocked / static_cast<double>(pool.message_games)}}
              : json(nullptr)}});
  }
  return rows;
}

}  // namespace hamr::server::experiment
