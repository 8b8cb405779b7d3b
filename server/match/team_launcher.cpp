#include "server/match/team_launcher.hpp"

namespace hamr::server::match {

std::string describe_exit(std::optional<int> code, std::optional<int> signal) {
  if (signal) {
    return "killed by signal " + std::to_string(*signal);
  }
  return "exit code " + std::to_string(code.value_or(-1));
}

}  // namespace hamr::server::match
