// Decision time of one robot per cycle, for each architecture of the
// registry (hamr, lma, reactive; issue 10): world model update and export,
// the Coordinator (HAMR: marking, auction) or the robot's own task keeping
// (the baselines), the architecture's deciding layers and say arbiter, and
// the command text, on the same synthetic sensor input for all three (the
// spec's example see with a moving time stamp, a sense_body and a
// team-mate's say every cycle, an injected task open). Reports the median
// and p99 of the per-cycle time as counters (microseconds); the target is
// p99 ≤ 2000.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ostream>
#include <streambuf>
#include <string>
#include <vector>

#include "agent/robot/architecture.hpp"
#include "agent/robot/robot.hpp"
#include "rcss/sensors/server_message.hpp"

namespace {

using namespace hamr::agent;
namespace sensors = hamr::rcss::sensors;

// Telemetry goes nowhere: every event is still rendered (on the deciding
// thread) and written by the writer thread.
class NullBuffer : public std::streambuf {
 protected:
  int overflow(int c) override { return c; }
  std::streamsize xsputn(const char*, std::streamsize count) override { return count; }
};

sensors::ServerMessage parse(const std::string& text) {
  return *sensors::parse_server_message(text);
}

std::string see(int time) {
  return "(see " + std::to_string(time) +
         " ((f c) 10 0 0 0) ((f r t) 70.8 -29) ((f r b) 70.8 29) ((f g r b) 62.8 6) "
         "((g r) 62.8 0) ((f g r t) 62.8 -6) ((f p r b) 50.4 24) ((f p r c) 46.1 0) "
         "((f r b 30) 73.7 24) ((b) 1 0 0 0) ((p \"HAMR\" 2) 11 27 0 0 90 90) "
         "((p \"Beta\" 9) 14.9 0 0 0 180 180) ((p \"Beta\" 1 goalie) 55 0 0 0 180 180) "
         "((l r) 62.8 90))";
}

std::string sense_body(int time) {
  return "(sense_body " + std::to_string(time) +
         " (view_mode high normal) (stamina 7000 1 130600) (speed 0.3 0) (head_angle 0) "
         "(kick 0) (dash 1) (turn 0) (say 1) (turn_neck 0) (catch 0) (move 0) (change_view 0))";
}

void BM_DecisionPerCycle(benchmark::State& state, const char* name) {
  NullBuffer null;
  std::ostream out(&null);
  telemetry::Telemetry telemetry(out, "HAMR", 1 << 16);
  const robot::Architecture& architecture = **robot::find_architecture(name);
  robot::RobotConfig config;
  config.coordinated = architecture.coordinated;
  config.talking = architecture.default_talking;
  robot::Robot player(config, architecture.make_layers({}, {}), architecture.make_arbiter(),
                      telemetry);
  player.absorb(parse("(init l 4 play_on)"));
  player.control(R"({"type":"inject_task","id":1,"kind":"mark","params":{"unum":9}})");
  std::vector<double> micros;
  int time = 1;
  for (auto _ : state) {
    state.PauseTiming();
    const auto body = parse(sense_body(time));
    const auto seen = parse(see(time));
    const auto heard = parse("(hear " + std::to_string(time) + " 30 our 2 \"" +
                             std::string(1, static_cast<char>('a' + time % 10)) + "2Bid150\")");
    state.ResumeTiming();
    const auto start = std::chrono::steady_clock::now();
    player.absorb(body);
    player.absorb(seen);
    player.absorb(heard);
    auto output = player.decide();
    benchmark::DoNotOptimize(output.commands);
    micros.push_back(std::chrono::duration<double, std::micro>(
                         std::chrono::steady_clock::now() - start)
                         .count());
    ++time;
  }
  std::sort(micros.begin(), micros.end());
  if (!micros.empty()) {
    state.counters["median_us"] = micros[micros.size() / 2];
    state.counters["p99_us"] = micros[std::min(micros.size() - 1, micros.size() * 99 / 100)];
  }
  telemetry.finish(time);
}
BENCHMARK_CAPTURE(BM_DecisionPerCycle, hamr, "hamr")
    ->Iterations(6000)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_DecisionPerCycle, lma, "lma")->Iterations(6000)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_DecisionPerCycle, reactive, "reactive")
    ->Iterations(6000)
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
