// Kill-robot latency on a real hamr-manager: live 11-v-11 synchronous
// matches of hamr-agent robots on the embedded hamr-sim, each robot but the
// goalies killed through the API while the match plays, one match after
// another until enough kills were timed.
//
//   cmake --build build-bench --target server_kill_bench
//   build-bench/bench/server/server_kill_bench
//
// KillRobot/kills:N — N kills (20 per match: left-2, right-2, left-3, ...,
// right-11), each sent once the match is in play_on and at least
// kCyclesBetweenKills cycles after the previous one. Counters, in ms:
// call_p50/p90/p99/max (from sending POST .../robots/{robot}/kill with the
// Bearer token to its 202 answer, on a kept keep-alive connection) and
// killed_p50/p90/p99/max (from sending the kill until GET .../robots, polled
// back to back, reports the robot "killed"); percentiles are nearest-rank.
// matches counts the matches used; refused the kills answered other than
// 202 (they are not timed). Every kill's figures also go to stdout as
// "kill ROBOT match M cycle C call_ms X killed_ms Y".

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include "bench/server/live_manager.hpp"

namespace {

using hamr::bench::server::LiveManager;
using hamr::bench::server::ManagerPrograms;
using nlohmann::json;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

constexpr int kPlayers = 11;
constexpr int kMaxMatches = 20;
constexpr int kFirstKillCycle = 50;
constexpr int kCyclesBetweenKills = 100;
constexpr auto kKilledTimeout = 10s;

ManagerPrograms programs() { return {HAMR_MANAGER_PATH, HAMR_SIM_PATH, HAMR_AGENT_PATH}; }

std::string match_target(int match, const std::string& tail = "") {
  return "/api/v1/matches/" + std::to_string(match) + tail;
}

// The robots killed in one match: every field player, alternating sides.
std::vector<std::string> kill_order() {
  std::vector<std::string> order;
  for (int unum = 2; unum <= kPlayers; ++unum) {
    order.push_back("left-" + std::to_string(unum));
    order.push_back("right-" + std::to_string(unum));
  }
  return order;
}

bool all_running(const json& robots) {
  const auto& items = robots["items"];
  return items.size() == 2U * kPlayers &&
         std::all_of(items.begin(), items.end(),
                     [](const json& robot) { return robot.value("state", "") == "running"; });
}

bool reports_killed(const json& robots, const std::string& id) {
  for (const auto& robot : robots["items"]) {
    if (robot.value("id", "") == id) {
      return robot.value("state", "") == "killed";
    }
  }
  return false;
}

double ms_between(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double, std::milli>(to - from).count();
}

// The nearest-rank percentile of `values` (0 when empty).
double percentile(std::vector<double> values, double fraction) {
  if (values.empty()) {
    return 0.0;
  }
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(std::ceil(fraction * static_cast<double>(values.size())));
  return values[std::clamp<std::size_t>(rank, 1, values.size()) - 1];
}

// What one benchmark run collected.
struct KillSamples {
  std::vector<double> call_ms;
  std::vector<double> killed_ms;
  int matches = 0;
  int refused = 0;
};

// Plays one match and kills its field players until `wanted` kills are
// timed in total; why it could not, if it could not.
std::string kill_in_one_match(LiveManager& manager, std::size_t wanted, KillSamples& samples) {
  const json body = {{"server", {{"half_time", 300}, {"seed", 100 + samples.matches}}},
                     {"left", {{"players", kPlayers}}},
                     {"right", {{"players", kPlayers}}}};
  const auto created = manager.call("POST", "/api/v1/matches", body.dump());
  if (created.status != 201) {
    return "create answered " + std::to_string(created.status) + ": " + created.body.dump();
  }
  ++samples.matches;
  const int id = created.body.value("id", 0);
  const auto running = manager.wait_for(match_target(id), [](const json& match) {
    return match.value("status", "") == "running" && match.value("cycle", 0) >= kFirstKillCycle;
  });
  if (!running || !manager.wait_for(match_target(id, "/robots"), all_running)) {
    return "match " + std::to_string(id) + " did not get all its robots running";
  }
  int next_cycle = kFirstKillCycle;
  for (const auto& robot : kill_order()) {
    if (samples.call_ms.size() >= wanted) {
      break;
    }
    const auto playing = manager.wait_for(match_target(id), [next_cycle](const json& match) {
      return match.value("status", "") != "running" ||
             (match.value("play_mode", "") == "play_on" && match.value("cycle", 0) >= next_cycle);
    });
    if (!playing || playing->value("status", "") != "running") {
      break;
    }
    const int cycle = playing->value("cycle", 0);
    next_cycle = cycle + kCyclesBetweenKills;
    const auto sent = Clock::now();
    const auto answer = manager.call("POST", match_target(id, "/robots/" + robot + "/kill"));
    const auto answered = Clock::now();
    if (answer.status != 202) {
      ++samples.refused;
      std::printf("kill %s match %d refused %d %s\n", robot.c_str(), id, answer.status,
                  answer.body.dump().c_str());
      continue;
    }
    std::optional<Clock::time_point> killed;
    while (!killed && Clock::now() - sent < kKilledTimeout) {
      const auto robots = manager.call("GET", match_target(id, "/robots"));
      if (robots.status == 200 && reports_killed(robots.body, robot)) {
        killed = Clock::now();
      }
    }
    if (!killed) {
      return robot + " of match " + std::to_string(id) + " not reported killed within 10 s";
    }
    samples.call_ms.push_back(ms_between(sent, answered));
    samples.killed_ms.push_back(ms_between(sent, *killed));
    std::printf("kill %s match %d cycle %d call_ms %.3f killed_ms %.3f\n", robot.c_str(), id,
                cycle, samples.call_ms.back(), samples.killed_ms.back());
  }
  // 409: the match ended by itself first.
  if (const auto stop = manager.call("POST", match_target(id, "/stop"));
      stop.status != 202 && stop.status != 409) {
    return "stop answered " + std::to_string(stop.status) + ": " + stop.body.dump();
  }
  const auto over = manager.wait_for(match_target(id), [](const json& match) {
    const auto status = match.value("status", "");
    return status != "starting" && status != "running";
  });
  return over ? "" : "match " + std::to_string(id) + " did not stop";
}

void BM_KillRobot(benchmark::State& state) {
  const auto wanted = static_cast<std::size_t>(state.range(0));
  for (auto _ : state) {
    auto manager = LiveManager::start(programs());
    if (!manager) {
      state.SkipWithError(manager.error().c_str());
      return;
    }
    const auto start = Clock::now();
    KillSamples samples;
    while (samples.call_ms.size() < wanted && samples.matches < kMaxMatches) {
      if (const auto why = kill_in_one_match(**manager, wanted, samples); !why.empty()) {
        state.SkipWithError(why.c_str());
        return;
      }
    }
    std::fflush(stdout);
    if (samples.call_ms.size() < wanted) {
      state.SkipWithError(("only " + std::to_string(samples.call_ms.size()) + " kills in " +
                           std::to_string(kMaxMatches) + " matches")
                              .c_str());
      return;
    }
    state.SetIterationTime(std::chrono::duration<double>(Clock::now() - start).count());
    if (const auto status = (*manager)->stop(); status != 0) {
      state.SkipWithError("hamr-manager did not exit 0 on SIGTERM");
      return;
    }
    state.counters["kills"] = static_cast<double>(samples.call_ms.size());
    state.counters["matches"] = samples.matches;
    state.counters["refused"] = samples.refused;
    for (const auto& [name, values] :
         {std::pair{"call", &samples.call_ms}, std::pair{"killed", &samples.killed_ms}}) {
      const std::string prefix(name);
      state.counters[prefix + "_p50_ms"] = percentile(*values, 0.50);
      state.counters[prefix + "_p90_ms"] = percentile(*values, 0.90);
      state.counters[prefix + "_p99_ms"] = percentile(*values, 0.99);
      state.counters[prefix + "_max_ms"] = percentile(*values, 1.0);
    }
  }
}
BENCHMARK(BM_KillRobot)
    ->ArgNames({"kills"})
    ->Arg(120)
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
