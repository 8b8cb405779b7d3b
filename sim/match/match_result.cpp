#include "sim/match/match_result.hpp"

#include <fmt/format.h>

namespace hamr::sim::match {

namespace {

// JSON string literal; team names are restricted to [A-Za-z0-9+-_] but log
// paths are not.
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          out += fmt::format("\\u{:04x}", static_cast<unsigned>(static_cast<unsigned char>(c)));
        } else {
          out.push_back(c);
        }
    }
  }
  out.push_back('"');
  return out;
}

std::string team_json(const MatchResult::TeamResult& team) {
  return fmt::format(
      R"({{"name":{},"score":{},"penalty_scored":{},"penalty_missed":{},"says":{}}})",
      quoted(team.name), team.score, team.penalty_scored, team.penalty_missed, team.says);
}

}  // namespace

MatchResult MatchResult::from_world(const world::World& world, std::uint32_t seed) {
  MatchResult result;
  for (std::size_t i = 0; i < 2; ++i) {
    const auto& team = world.teams[i];
    result.teams[i] = TeamResult{team.name, team.score, team.penalty_scored,
                                 team.penalty_missed, team.say_count};
  }
  result.cycles = world.time;
  result.seed = seed;
  return result;
}

std::string MatchResult::score_line() const {
  return fmt::format("Score: {} - {}", teams[0].score, teams[1].score);
}

std::string MatchResult::to_json() const {
  return fmt::format(R"({{"left":{},"right":{},"cycles":{},"seed":{},"game_log":{},"text_log":{}}})",
                     team_json(teams[0]), team_json(teams[1]), cycles, seed, quoted(game_log),
                     quoted(text_log));
}

}  // namespace hamr::sim::match
