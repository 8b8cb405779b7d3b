#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "tests/support/scripted_player.hpp"
#include "tests/support/udp_client.hpp"

namespace hamr::test_support {

// A team of ScriptedPlayers, each on its own UDP socket, driven by one
// thread: connects them one after another (the first as goalie), then
// answers the server until every player heard time_over or the server has
// been silent for `idle_timeout`. Owns its players and sockets; not
// thread-safe.
class TestTeam {
 public:
  struct Options {
    std::string team = "HamrTest";
    std::uint16_t port = 6000;
    int players = 11;
    std::chrono::milliseconds idle_timeout{10000};
    // Where the team says `TEAM: half_time at cycle N` once, when its first
    // player hears the half time (as HELIOS base's players print during the
    // match); nowhere when null.
    std::ostream* announce = nullptr;
  };

  explicit TestTeam(Options options);

  // Connects and plays. Returns true when the match ran to time_over,
  // false when a player could not connect or the server fell silent.
  [[nodiscard]] bool run();

  // Cycles the players saw (the highest sense_body time).
  int cycles_seen() const;

 private:
  struct Member {
    ScriptedPlayer brain;
    std::unique_ptr<UdpClient> socket;
  };

  Options options_;
  std::vector<Member> members_;
  bool half_time_announced_ = false;
};

}  // namespace hamr::test_support
