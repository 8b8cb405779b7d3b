#include "sim/log/log_name.hpp"

#include <array>

namespace hamr::sim::log {

namespace {

void append_side(std::string& out, const world::Team& team, const std::string& coach,
                 bool with_penalties, bool won_penalties) {
  if (team.name.empty()) {
    out += "null";
    return;
  }
  out += team.name;
  out.push_back('_');
  if (!coach.empty()) {
    out += coach;
    out.push_back('_');
  }
  out += std::to_string(team.score);
  if (with_penalties) {
    out.push_back('_');
    out += std::to_string(team.penalty_scored);
    if (won_penalties) {
      out.push_back('w');
    }
  }
}

}  // namespace

std::string team_name_score(const world::World& world, const CoachNames& coaches) {
  const world::Team& l = world.teams[0];
  const world::Team& r = world.teams[1];
  const bool penalties = l.score == r.score && l.penalty_scored + l.penalty_missed > 0 &&
                         r.penalty_scored + r.penalty_missed > 0;
  std::string out;
  append_side(out, l, coaches[0], penalties, l.penalty_scored > r.penalty_scored);
  out += "-vs-";
  append_side(out, r, coaches[1], penalties, r.penalty_scored > l.penalty_scored);
  return out;
}

std::string open_log_path(const std::string& dir, bool fixed, const std::string& fixed_name,
                          std::string_view suffix) {
  std::string path = dir;
  if (path.empty() || path.back() != '/') {
    path.push_back('/');
  }
  path += fixed ? fixed_name : std::string("incomplete");
  path += suffix;
  return path;
}

std::string final_log_path(const std::string& dir, bool dated, const std::string& date_format,
                           const std::tm& start, const std::string& name_score,
                           const std::string& suffix) {
  std::string path = dir;
  if (path.empty() || path.back() != '/') {
    path.push_back('/');
  }
  if (dated) {
    std::array<char, 32> buffer{};
    const std::size_t n = std::strftime(buffer.data(), buffer.size(), date_format.c_str(), &start);
    path.append(buffer.data(), n);
  }
  path += name_score;
  path += suffix;
  return path;
}

}  // namespace hamr::sim::log
