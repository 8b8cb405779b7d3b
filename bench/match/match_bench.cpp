// The wall time of a whole synchronous match: hamr-sim's Server in-process
// (synch mode, auto mode, default 2 × 3000 cycles, game and text logs on)
// and 22 trivial UDP clients on one thread that answer every (think) with
// (dash 50)(done). Run: build/bench/match/match_bench
#include <poll.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <benchmark/benchmark.h>

#include "sim/clock/time_source.hpp"
#include "sim/match/options.hpp"
#include "sim/match/server.hpp"
#include "tests/support/udp_client.hpp"

namespace {

using std::chrono::milliseconds;
using hamr::test_support::UdpClient;

// Connects 11 players for each of two teams, then answers (think) with a
// dash and (done) until every client heard time_over (or the server went
// quiet for a second).
void play_trivial_clients(std::uint16_t port) {
  std::vector<std::unique_ptr<UdpClient>> clients;
  for (const char* team : {"BenchL", "BenchR"}) {
    for (int i = 0; i < 11; ++i) {
      auto client = std::make_unique<UdpClient>(port);
      client->send(std::string("(init ") + team + " (version 19))");
      while (const auto reply = client->receive(milliseconds(1000))) {
        if (reply->starts_with("(init")) {
          break;
        }
      }
      clients.push_back(std::move(client));
    }
  }
  std::vector<pollfd> descriptors;
  for (auto& client : clients) {
    descriptors.push_back(pollfd{client->native_handle(), POLLIN, 0});
  }
  std::vector<bool> over(clients.size(), false);
  std::size_t finished = 0;
  while (finished < clients.size()) {
    if (::poll(descriptors.data(), descriptors.size(), 1000) <= 0) {
      return;
    }
    for (std::size_t i = 0; i < clients.size(); ++i) {
      if ((descriptors[i].revents & POLLIN) == 0) {
        continue;
      }
      while (const auto text = clients[i]->receive(milliseconds(0))) {
        if (*text == "(think)") {
          clients[i]->send("(dash 50)(done)");
        } else if (!over[i] && text->find("referee time_over") != std::string::npos) {
          over[i] = true;
          ++finished;
        }
      }
    }
  }
}

void BM_SynchronousMatch(benchmark::State& state) {
  const auto log_dir = std::filesystem::temp_directory_path() / "hamr-match-bench";
  for (auto _ : state) {
    hamr::sim::match::Options options;
    options.server.synch_mode = true;
    options.server.auto_mode = true;
    options.server.port = 0;
    options.server.coach_port = 0;
    options.server.olcoach_port = 0;
    options.server.nr_extra_halfs = 0;
    options.server.penalty_shoot_outs = false;
    options.server.game_over_wait = 1;
    options.server.game_log_dir = log_dir.string();
    options.server.text_log_dir = log_dir.string();
    options.seed = 1;
    hamr::sim::clock::SteadyTimeSource time;
    auto server = hamr::sim::match::Server::create(options, time);
    if (!server) {
      state.SkipWithError(server.error().c_str());
      return;
    }
    std::thread clients(play_trivial_clients, (*server)->player_port());
    auto result = (*server)->run();
    clients.join();
    if (!result) {
      state.SkipWithError(result.error().c_str());
      return;
    }
    state.counters["cycles"] = result->cycles;
  }
  std::filesystem::remove_all(log_dir);
}

BENCHMARK(BM_SynchronousMatch)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
