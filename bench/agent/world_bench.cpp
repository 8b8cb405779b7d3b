// What a robot spends on its senses each cycle, below the decision layers:
// decoding a see and a sense_body (the S-expression reader and the sensor
// decoders), the world model taking them in and exporting its WorldState
// (localisation, tracking, the high-level analysis), and the high-level
// analysis alone on a state where all 21 other players and a rolling ball
// are known (22 interceptions). The see is a full one of protocol 19, as a
// still player at (-10, 5) facing the opponents' goal sees it: 21 flags and
// goals (rounded as the server does), a line, the ball and 8 players.
#include <benchmark/benchmark.h>

#include <string>

#include "agent/world/high_level_world_model.hpp"
#include "agent/world/world_model.hpp"
#include "rcss/sensors/server_message.hpp"

namespace {

using namespace hamr::agent::world;
namespace sensors = hamr::rcss::sensors;

std::string see(int time) {
  return "(see " + std::to_string(time) +
         " ((f c) 11.2 -27) ((f r t) 73.7 -32) ((f r b) 68.9 25) ((f g r b) 62.5 2) "
         "((g r) 62.7 -5) ((f g r t) 63.6 -11) ((f p r b) 48.4 18) ((f p r c) 46.3 -6) "
         "((f p r t) 52.4 -29) ((f t r 40) 66.6 -41) ((f t r 50) 74.4 -36) "
         "((f b r 30) 52.5 40) ((f b r 40) 60.5 34) ((f b r 50) 69.0 30) ((f r 0) 67.7 -4) "
         "((f r t 10) 69.1 -13) ((f r t 20) 72.0 -20) ((f r t 30) 76.0 -27) "
         "((f r b 10) 67.7 4) ((f r b 20) 69.1 13) ((f r b 30) 72.0 20) ((l r) 62.5 -90) "
         "((b) 12.2 -8 0.24 -1.1) ((p \"HAMR\" 7) 14.9 -30 0 0 45 45) "
         "((p \"HAMR\" 9) 27.1 12 0.1 2 -30 -30) ((p \"HAMR\") 40.4 -20) "
         "((p \"Beta\" 2) 22.2 5 -0.2 1 180 180) ((p \"Beta\" 4) 30 -12 0 0 170 170) "
         "((p \"Beta\" 6) 18.2 20 0.4 -3 -160 -160) ((p \"Beta\") 45 3) "
         "((p \"Beta\" 1 goalie) 58 -3 0 0 180 180))";
}

std::string sense_body(int time) {
  return "(sense_body " + std::to_string(time) +
         " (view_mode high normal) (stamina 7000 1 130600) (speed 0 0) (head_angle 0) "
         "(kick 0) (dash 1) (turn 0) (say 1) (turn_neck 0) (catch 0) (move 0) (change_view 0) "
         "(arm (movable 0) (expires 0) (target 0 0) (count 0)) (focus (target none) (count 0)) "
         "(tackle (expires 0) (count 0)) (collision none) (foul (charged 0) (card none)) "
         "(focus_point 0 0))";
}

void BM_ParseSeeAndSenseBody(benchmark::State& state) {
  const std::string seen = see(10);
  const std::string body = sense_body(10);
  for (auto _ : state) {
    auto parsed_see = sensors::parse_server_message(seen);
    auto parsed_body = sensors::parse_server_message(body);
    benchmark::DoNotOptimize(parsed_see);
    benchmark::DoNotOptimize(parsed_body);
  }
}
BENCHMARK(BM_ParseSeeAndSenseBody)->Unit(benchmark::kMicrosecond);

void BM_WorldModelUpdateAndState(benchmark::State& state) {
  WorldModel model("HAMR", false);
  model.update(*sensors::parse_server_message("(init l 4 play_on)"));
  int time = 1;
  for (auto _ : state) {
    state.PauseTiming();
    const auto body = *sensors::parse_server_message(sense_body(time));
    const auto seen = *sensors::parse_server_message(see(time));
    state.ResumeTiming();
    model.update(body);
    model.update(seen);
    auto exported = model.state();
    benchmark::DoNotOptimize(exported);
    ++time;
  }
}
BENCHMARK(BM_WorldModelUpdateAndState)->Unit(benchmark::kMicrosecond);

// Argument 0: the dash models are worked out in each analysis; 1: from the
// table a WorldModel keeps (HighLevelWorldModel::dash_models()).
void BM_AnalyseWithEveryPlayerKnown(benchmark::State& state) {
  const hamr::rcss::params::ServerParams server;
  const std::vector<hamr::rcss::params::PlayerType> types{
      hamr::rcss::params::PlayerType::from_defaults(server)};
  const auto dash_models = HighLevelWorldModel::dash_models(server, types);
  const HighLevelWorldModel hlwm =
      state.range(0) == 0 ? HighLevelWorldModel(server, types)
                          : HighLevelWorldModel(server, types, dash_models);
  WorldState world;
  world.cycle = 100;
  world.self_unum = 4;
  world.play_mode = hamr::rcss::PlayMode::PlayOn;
  for (std::size_t i = 0; i < world.teammates.size(); ++i) {
    for (auto* team : {&world.teammates, &world.opponents}) {
      PlayerEstimate& player = (*team)[i];
      const double sign = team == &world.teammates ? -1.0 : 1.0;
      player.position = {sign * (5.0 + 4.0 * static_cast<double>(i)),
                         -30.0 + 6.0 * static_cast<double>(i)};
      player.velocity = {0.1 * sign, 0.05};
      player.body_deg = 30.0 * static_cast<double>(i);
      player.seen_cycle = 99;
      player.confidence = 0.9;
      player.goalie = i == 0;
    }
  }
  world.ball.position = {8.0, 3.0};
  world.ball.velocity = {1.2, -0.6};
  world.ball.seen_cycle = 99;
  world.ball.confidence = 1.0;
  for (auto _ : state) {
    auto analysed = hlwm.analyse(world);
    benchmark::DoNotOptimize(analysed);
  }
}
BENCHMARK(BM_AnalyseWithEveryPlayerKnown)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
