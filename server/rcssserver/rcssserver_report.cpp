#include "server/rcssserver/rcssserver_report.hpp"

#include <charconv>
#include <string_view>
#include <system_error>
#include <utility>

namespace hamr::server::rcssserver {

namespace {

constexpr std::string_view kMissedCycle = "Someone missed a cycle at ";
constexpr std::string_view kGaveUp = "Waiting too long for clients! Exiting";
constexpr std::string_view kRandomSeed = "Simulator Random Seed: ";
constexpr std::string_view kCommandLine = "cmd line args: ";
constexpr std::string_view kError = "error: ";
constexpr std::string_view kGameOver = "Game Over. Exiting...";
constexpr std::string_view kScore = "Score: ";

// The whole rest of `text` as a number of type T.
template <typename T>
std::optional<T> whole_number(std::string_view text) {
  T value{};
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (error != std::errc() || stop != end || text.empty()) {
    return std::nullopt;
  }
  return value;
}

std::string_view trim(std::string_view line) {
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) {
    line.remove_suffix(1);
  }
  while (!line.empty() && (line.front() == ' ' || line.front() == '\t')) {
    line.remove_prefix(1);
  }
  return line;
}

// "L - R" as two scores.
std::optional<std::pair<int, int>> score_pair(std::string_view text) {
  const auto dash = text.find(" - ");
  if (dash == std::string_view::npos) {
    return std::nullopt;
  }
  const auto left = whole_number<int>(text.substr(0, dash));
  const auto right = whole_number<int>(text.substr(dash + 3));
  if (!left || !right) {
    return std::nullopt;
  }
  return std::pair{*left, *right};
}

}  // namespace

ReportLine read_report_line(std::string_view line) {
  line = trim(line);
  if (line.starts_with(kMissedCycle)) {
    if (const auto cycle = whole_number<int>(line.substr(kMissedCycle.size()))) {
      return ReportLine{ReportLine::Kind::MissedCycle, *cycle, 0, {}};
    }
  } else if (line == kGaveUp) {
    return ReportLine{ReportLine::Kind::GaveUpWaiting, 0, 0, {}};
  } else if (line.starts_with(kRandomSeed)) {
    if (const auto seed = whole_number<long long>(line.substr(kRandomSeed.size()))) {
      return ReportLine{ReportLine::Kind::RandomSeed, 0, *seed, {}};
    }
  } else if (line == kGameOver) {
    return ReportLine{ReportLine::Kind::GameOver, 0, 0, {}};
  } else if (line.starts_with(kScore)) {
    if (const auto score = score_pair(line.substr(kScore.size()))) {
      ReportLine report{ReportLine::Kind::FinalScore, 0, 0, {}};
      report.left = score->first;
      report.right = score->second;
      return report;
    }
  } else if (line.starts_with(kCommandLine)) {
    // "cmd line args: 1: error: 'server' has no parameter called 'x'".
    if (const auto at = line.find(kError); at != std::string_view::npos) {
      return ReportLine{ReportLine::Kind::OptionError, 0, 0,
                        std::string(line.substr(at + kError.size()))};
    }
  }
  return ReportLine{};
}

bool MissedCycleRun::missed(int cycle) {
  if (length_ > 0 && cycle == last_) {
    return false;  // told twice
  }
  if (length_ > 0 && cycle == last_ + 1) {
    ++length_;
  } else {
    first_ = cycle;
    length_ = 1;
  }
  last_ = cycle;
  return length_ == limit_;
}

}  // namespace hamr::server::rcssserver
