#include "server/match/rcg_replay.hpp"

#include <charconv>
#include <fstream>
#include <string_view>

#include "server/match/monitor_client.hpp"

namespace hamr::server::match {

namespace {

bool starts_with(std::string_view line, std::string_view prefix) {
  return line.substr(0, prefix.size()) == prefix;
}

// The TIME of a `(show TIME …` line, nullopt when it has none.
std::optional<int> show_time(std::string_view line) {
  constexpr std::string_view kShow = "(show ";
  line.remove_prefix(kShow.size());
  int time = 0;
  const auto [end, error] = std::from_chars(line.data(), line.data() + line.size(), time);
  if (error != std::errc() || end == line.data()) {
    return std::nullopt;
  }
  return time;
}

}  // namespace

tl::expected<ReplayPage, std::string> read_replay_frames(const std::filesystem::path& path,
                                                         int from, int to, bool complete,
                                                         int step) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return tl::make_unexpected("cannot open the game log " + path.string());
  }
  std::string line;
  if (!std::getline(in, line) || !(line.starts_with("ULG4") || line.starts_with("ULG5") ||
                                   line.starts_with("ULG6"))) {
    return tl::make_unexpected("not a text RCG game log (ULG4, ULG5 or ULG6)");
  }
  MonitorParser parser;
  ReplayPage page;
  // The first cycle of the next slot that has no frame yet.
  int next_slot = from;
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (!complete && in.eof()) {
      break;  // the writer's last line may be half written
    }
    std::string_view text = line;
    if (!text.empty() && text.back() == '\r') {
      text.remove_suffix(1);
    }
    const bool show = starts_with(text, "(show ");
    if (!show && !starts_with(text, "(playmode ") && !starts_with(text, "(team ")) {
      continue;
    }
    if (show) {
      const auto time = show_time(text);
      if (!time) {
        return tl::make_unexpected("line " + std::to_string(number) + ": show without a time");
      }
      if (*time > to) {
        page.next = *time;
        break;
      }
      const bool repeat = !page.frames.empty() && page.frames.back().cycle == *time;
      if (*time < next_slot && !repeat) {
        continue;
      }
      if (!repeat) {
        next_slot = from + ((*time - from) / step + 1) * step;
      }
    }
    auto parsed = parser.parse(text);
    if (!parsed) {
      return tl::make_unexpected("line " + std::to_string(number) + ": " + parsed.error().message);
    }
    if (*parsed) {
      if (!page.frames.empty() && page.frames.back().cycle == (*parsed)->cycle) {
        page.frames.back() = std::move(**parsed);
      } else {
        page.frames.push_back(std::move(**parsed));
      }
    }
  }
  if (in.bad()) {
    return tl::make_unexpected("cannot read the game log " + path.string());
  }
  return page;
}

}  // namespace hamr::server::match
