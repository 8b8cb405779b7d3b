#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tests/support/child_process.hpp"

namespace hamr::server::match::testing {

// A hamr-sim in synchronous mode on ephemeral ports with a trainer port
// (server::coach_w_referee), no logs; the ports come from its banner.
// Killed with the object.
struct HamrSimProcess {
  std::optional<test_support::ChildProcess> process;
  std::uint16_t player_port = 0;
  std::uint16_t trainer_port = 0;

  // False (and no process) when it did not start or print its banner.
  bool start(std::vector<std::string> extra = {}) {
    std::vector<std::string> argv = {HAMR_SIM_PATH,
                                     "server::synch_mode=true",
                                     "server::port=0",
                                     "server::coach_port=0",
                                     "server::olcoach_port=0",
                                     "server::coach_w_referee=true",
                                     "server::game_logging=false",
                                     "server::text_logging=false",
                                     "hamr::seed=3"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    auto spawned = test_support::ChildProcess::spawn(argv);
    if (!spawned) {
      return false;
    }
    process.emplace(std::move(*spawned));
    const auto banner = process->read_line(std::chrono::seconds(10));
    const std::string players = "players on port ";
    const std::string trainer = "trainer on ";
    if (!banner || banner->find(players) == std::string::npos ||
        banner->find(trainer) == std::string::npos) {
      process.reset();
      return false;
    }
    player_port = static_cast<std::uint16_t>(
        std::stoi(banner->substr(banner->find(players) + players.size())));
    trainer_port = static_cast<std::uint16_t>(
        std::stoi(banner->substr(banner->find(trainer) + trainer.size())));
    return true;
  }
};

}  // namespace hamr::server::match::testing
