// The whole simulation step with 22 in-process scripted players in play_on:
// each player turns to the ball, dashes after it and kicks it towards the
// opponent goal when it can. Reports simulated cycles per second.
#include <cmath>
#include <numbers>
#include <vector>

#include <benchmark/benchmark.h>

#include "rcss/params/player_type.hpp"
#include "rcss/params/server_params.hpp"
#include "sim/physics/simulator.hpp"
#include "sim/referee/referee_listener.hpp"
#include "sim/world/world_factory.hpp"

namespace {

using hamr::rcss::Side;
namespace world = hamr::sim::world;

constexpr double kPi = std::numbers::pi;
constexpr double kRadToDeg = 180.0 / kPi;

world::World make_match() {
  hamr::rcss::params::ServerParams params;
  std::vector<hamr::rcss::params::PlayerType> types(
      18, hamr::rcss::params::PlayerType::from_defaults(params));
  for (int id = 0; id < 18; ++id) types[static_cast<std::size_t>(id)].id = id;
  world::World w = world::make_world(params, std::move(types), 2024);
  w.team(Side::Left).name = "BenchL";
  w.team(Side::Right).name = "BenchR";
  for (const Side side : {Side::Left, Side::Right}) {
    const double s = hamr::rcss::sign(side);
    for (int unum = 1; unum <= 11; ++unum) {
      world::Player& p = world::connect_player(w, side, unum, unum == 1, 19);
      p.pos = {-s * (unum == 1 ? 50.0 : 3.0 + 4.0 * unum), -25.0 + 5.0 * unum};
    }
  }
  return w;
}

// One cycle of commands for every player: the scripted "chase and shoot".
void think(hamr::sim::physics::Simulator& sim, world::World& w) {
  const Eigen::Vector2d ball = w.ball.pos;
  for (world::Player& p : w.players) {
    const double s = hamr::rcss::sign(p.side);
    const Eigen::Vector2d to_ball = ball - p.pos;
    const double ball_dir = std::remainder(std::atan2(to_ball.y(), to_ball.x()) - p.body, 2 * kPi);
    if (to_ball.norm() < w.type_of(p).kickable_area(w.params)) {
      const Eigen::Vector2d to_goal = Eigen::Vector2d(52.5 * s, 0.0) - p.pos;
      const double goal_dir =
          std::remainder(std::atan2(to_goal.y(), to_goal.x()) - p.body, 2 * kPi);
      sim.kick(p, 100.0, goal_dir * kRadToDeg);
    } else if (std::fabs(ball_dir) > 0.2) {
      sim.turn(p, ball_dir * kRadToDeg);
    } else {
      sim.dash(p, 100.0);
    }
    sim.turn_neck(p, 0.0);
  }
}

void BM_SimulationStep(benchmark::State& state) {
  world::World w = make_match();
  hamr::sim::referee::NullRefereeListener listener;
  hamr::sim::physics::Simulator sim(w, listener);
  sim.kick_off();
  sim.change_play_mode(hamr::rcss::PlayMode::PlayOn);
  for (auto _ : state) {
    think(sim, w);
    sim.step();
    sim.finish_cycle();
    if (w.play_mode == hamr::rcss::PlayMode::TimeOver) {
      state.PauseTiming();
      w = make_match();
      sim.kick_off();
      sim.change_play_mode(hamr::rcss::PlayMode::PlayOn);
      state.ResumeTiming();
    }
  }
  state.counters["cycles_per_second"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  benchmark::DoNotOptimize(w.ball.pos);
}
BENCHMARK(BM_SimulationStep);

}  // namespace

BENCHMARK_MAIN();
