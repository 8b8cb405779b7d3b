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
  Command command;
  switch (key) {
    case ' ':
      if (at_end_) {
        playing_ = true;
        command = {Kind::Seek, 0};
      } else {
        playing_ = !playing_;
        command = {Kind::Changed, 0};
      }
      break;
    case 's': {
      // The next of 1x, 4x, 16x above the speed now, else back to 1x.
      const auto* next = std::upper_bound(kSpeeds.begin(), kSpeeds.end(), speed_);
      speed_ = next == kSpeeds.end() ? kSpeeds.front() : *next;
      command = {Kind::Changed, 0};
      break;
    }
    case ',':
      command = {Kind::Seek, std::max(0, cycle - kSeekCycles)};
      break;
    case '.':
      command = {Kind::Seek, std::min(last_cycle_, cycle + kSeekCycles)};
      break;
    case '[': {
      const auto at = std::lower_bound(events_.begin(), events_.end(), cycle);
      if (at != events_.begin()) {
        command = {Kind::Seek, *(at - 1)};
      }
      break;
    }
    case ']': {
      const auto at = std::upper_bound(events_.begin(), events_.end(), cycle);
      if (at != events_.end()) {
        command = {Kind::Seek, *at};
      }
      break;
    }
    case 'q':
      command = {Kind::Quit, 0};
      break;
    default:
      break;
  }
  if (command.kind == Kind::Seek) {
    at_end_ = false;
  }
  return command;
}

std::string ReplayControl::status_line() const {
  return fmt::format("replay: {} at {}x  space {}  s speed  , . 100 cycles  [ ] event  q quit",
                     playing_ ? "playing" : "paused", speed_, playing_ ? "pause" : "play");
}

}  // namespace hamr::cli::watch
