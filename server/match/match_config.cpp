#include "server/match/match_config.hpp"

#include <array>

#include "agent/architecture_names.hpp"

namespace hamr::server::match {
namespace {

constexpr std::array kAllArchitectures = {Architecture::Hamr, Architecture::Lma,
                                          Architecture::Reactive};
static_assert(kAllArchitectures.size() == architectures::kArchitectures.size() &&
                  architectures::kArchitectures[0].name == "hamr" &&
                  architectures::kArchitectures[1].name == "lma" &&
                  architectures::kArchitectures[2].name == "reactive",
              "Architecture follows agent/architecture_names.hpp");

}  // namespace

const char* to_string(ServerKind kind) {
  switch (kind) {
    case ServerKind::Embedded:
      return "embedded";
    case ServerKind::Rcssserver:
      return "rcssserver";
    case ServerKind::External:
      return "external";
  }
  return "embedded";
}

const char* to_string(Architecture architecture) {
  // The names are literals, so their data is NUL-terminated.
  return architectures::kArchitectures[static_cast<std::size_t>(architecture)].name.data();
}

std::optional<int> goalie_unum(const TeamConfig& team) {
  if (team.command) {
    return std::nullopt;
  }
  return kAgentGoalieUnum;
}

std::string team_stack(const TeamConfig& team) {
  return team.command ? std::string(kCommandStack) : to_string(team.architecture);
}

bool server_takes_seed(ServerKind kind) { return kind == ServerKind::Embedded; }

std::optional<ServerKind> server_kind_from_string(const std::string& text) {
  for (const auto kind : {ServerKind::Embedded, ServerKind::Rcssserver, ServerKind::External}) {
    if (text == to_string(kind)) {
      return kind;
    }
  }
  return std::nullopt;
}

std::optional<Architecture> architecture_from_string(const std::string& text) {
  for (const auto architecture : kAllArchitectures) {
    if (text == to_string(architecture)) {
      return architecture;
    }
  }
  return std::nullopt;
}

}  // namespace hamr::server::match
