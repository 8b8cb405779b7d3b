#include "cli/watch/replay_control.hpp"

#include <algorithm>
#include <array>

#include <fmt/format.h>

namespace hamr::cli::watch {
namespace {

constexpr std::array<int, 3> kSpeeds{1, 4, 16};

}  // namespace

ReplayControl::ReplayControl(int speed, std::vector<int> events, int last_cycle)
    : speed_(speed), events_(std::move(events)), last_cycle_(last_cycle) {
  std::sort(events_.begin(), events_.end());
  events_.erase(std::unique(events_.begin(), events_.end()), events_.end());
}

ReplayControl::Command ReplayControl::key(char key, int cycle) {
  using Kind = Command::Kind;
  switch (key) {
    case ' ':
      if (!playing_ && cycle >= last_cycle_) {
        playing_ = true;
        return {Kind::Seek, 0};
      }
      playing_ = !playing_;
      return {Kind::Changed, 0};
    case 's': {
      // The next of 1x, 4x, 16x above the speed now, else back to 1x.
      const auto* next = std::upper_bound(kSpeeds.begin(), kSpeeds.end(), speed_);
      speed_ = next == kSpeeds.end() ? kSpeeds.front() : *next;
      return {Kind::Changed, 0};
    }
    case ',':
      return {Kind::Seek, std::max(0, cycle - kSeekCycles)};
    case '.':
      return {Kind::Seek, std::min(last_cycle_, cycle + kSeekCycles)};
    case '[': {
      const auto at = std::lower_bound(events_.begin(), events_.end(), cycle);
      return at == events_.begin() ? Command{} : Command{Kind::Seek, *(at - 1)};
    }
    case ']': {
      const auto at = std::upper_bound(events_.begin(), events_.end(), cycle);
      return at == events_.end() ? Command{} : Command{Kind::Seek, *at};
    }
    case 'q':
      return {Kind::Quit, 0};
    default:
      return {};
  }
}

std::string ReplayControl::status_line() const {
  return fmt::format("replay: {} at {}x  space {}  s speed  , . 100 cycles  [ ] event  q quit",
                     playing_ ? "playing" : "paused", speed_, playing_ ? "pause" : "play");
}

}  // namespace hamr::cli::watch
