#pragma once

#include <span>
#include <string_view>

#include <Eigen/Core>

namespace hamr::rcss::geometry {

// The RCSS landmarks (spec §6.2): 53 flags and 2 goals that `see` reports,
// in rcssserver's see order, and the four pitch lines. The tables are built
// once, immutable, and safe to read from any thread.

enum class LandmarkKind { Flag, Goal };

struct Landmark {
  // Short name as printed inside `see` (v6+): "f c", "g r", "f r t 10".
  std::string_view name;
  // Long name for protocol versions < 6: "flag c", "goal r", "flag r t 10".
  std::string_view long_name;
  Eigen::Vector2d position;
  LandmarkKind kind;
};

// A pitch line: the segment from `start` to `end`.
struct Line {
  // Short name "l l", "l r", "l t", "l b"; long name "line l"….
  std::string_view name;
  std::string_view long_name;
  Eigen::Vector2d start;
  Eigen::Vector2d end;
};

// The 55 flags and goals in see order ("f c" first, "f l b 30" last).
std::span<const Landmark> landmarks();

// The four lines: left, right, top, bottom.
std::span<const Line> lines();

// The landmark with short name `name` ("f c", "g l"), or nullptr.
const Landmark* find_landmark(std::string_view name);

// The line with short name `name` ("l t"), or nullptr.
const Line* find_line(std::string_view name);

}  // namespace hamr::rcss::geometry
