// hamr-test-team: connects a team of scripted players to an RCSS server.
//   hamr-test-team [TEAM] [PORT] [PLAYERS]
// Prints "TEAM: half_time at cycle N" at the half time and how it ended;
// exits 0 once every player heard time_over, 1 otherwise.
#include <cstdlib>
#include <iostream>
#include <string>

#include "tests/support/test_team.hpp"

int main(int argc, char** argv) {
  hamr::test_support::TestTeam::Options options;
  if (argc > 1) {
    options.team = argv[1];
  }
  if (argc > 2) {
    options.port = static_cast<std::uint16_t>(std::atoi(argv[2]));
  }
  if (argc > 3) {
    options.players = std::atoi(argv[3]);
  }
  if (options.players < 1 || options.players > 11) {
    std::cerr << "usage: hamr-test-team [TEAM] [PORT] [PLAYERS 1-11]\n";
    return 2;
  }
  options.announce = &std::cout;
  hamr::test_support::TestTeam team(options);
  const bool ok = team.run();
  std::cout << options.team << ": " << (ok ? "played to time_over" : "stopped early")
            << " after " << team.cycles_seen() << " cycles" << std::endl;
  return ok ? 0 : 1;
}
