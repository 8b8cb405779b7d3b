#include "rcss/geometry/landmarks.hpp"

#include <algorithm>
#include <array>

namespace hamr::rcss::geometry {
namespace {

// rcssserver's default landmarks (landmarkreader.cpp with no landmark file,
// goal_width 14.02), in the order Field registers them, which is the order
// `see` reports them in.
const std::array<Landmark, 55>& landmark_table() {
  static const std::array<Landmark, 55> table = {{
      {"f c", "flag c", {0.0, 0.0}, LandmarkKind::Flag},
      {"f c t", "flag c t", {0.0, -34.0}, LandmarkKind::Flag},
      {"f c b", "flag c b", {0.0, 34.0}, LandmarkKind::Flag},
      {"f r t", "flag r t", {52.5, -34.0}, LandmarkKind::Flag},
      {"f r b", "flag r b", {52.5, 34.0}, LandmarkKind::Flag},
      {"f l t", "flag l t", {-52.5, -34.0}, LandmarkKind::Flag},
      {"f l b", "flag l b", {-52.5, 34.0}, LandmarkKind::Flag},
      {"f g r b", "flag g r b", {52.5, 7.01}, LandmarkKind::Flag},
      {"g r", "goal r", {52.5, 0.0}, LandmarkKind::Goal},
      {"f g r t", "flag g r t", {52.5, -7.01}, LandmarkKind::Flag},
      {"f g l b", "flag g l b", {-52.5, 7.01}, LandmarkKind::Flag},
      {"g l", "goal l", {-52.5, 0.0}, LandmarkKind::Goal},
      {"f g l t", "flag g l t", {-52.5, -7.01}, LandmarkKind::Flag},
      {"f p r b", "flag p r b", {36.0, 20.16}, LandmarkKind::Flag},
      {"f p r c", "flag p r c", {36.0, 0.0}, LandmarkKind::Flag},
      {"f p r t", "flag p r t", {36.0, -20.16}, LandmarkKind::Flag},
      {"f p l b", "flag p l b", {-36.0, 20.16}, LandmarkKind::Flag},
      {"f p l c", "flag p l c", {-36.0, 0.0}, LandmarkKind::Flag},
      {"f p l t", "flag p l t", {-36.0, -20.16}, LandmarkKind::Flag},
      {"f t 0", "flag t 0", {0.0, -39.0}, LandmarkKind::Flag},
      {"f t r 10", "flag t r 10", {10.0, -39.0}, LandmarkKind::Flag},
      {"f t r 20", "flag t r 20", {20.0, -39.0}, LandmarkKind::Flag},
      {"f t r 30", "flag t r 30", {30.0, -39.0}, LandmarkKind::Flag},
      {"f t r 40", "flag t r 40", {40.0, -39.0}, LandmarkKind::Flag},
      {"f t r 50", "flag t r 50", {50.0, -39.0}, LandmarkKind::Flag},
      {"f t l 10", "flag t l 10", {-10.0, -39.0}, LandmarkKind::Flag},
      {"f t l 20", "flag t l 20", {-20.0, -39.0}, LandmarkKind::Flag},
      {"f t l 30", "flag t l 30", {-30.0, -39.0}, LandmarkKind::Flag},
      {"f t l 40", "flag t l 40", {-40.0, -39.0}, LandmarkKind::Flag},
      {"f t l 50", "flag t l 50", {-50.0, -39.0}, LandmarkKind::Flag},
      {"f b 0", "flag b 0", {0.0, 39.0}, LandmarkKind::Flag},
      {"f b r 10", "flag b r 10", {10.0, 39.0}, LandmarkKind::Flag},
      {"f b r 20", "flag b r 20", {20.0, 39.0}, LandmarkKind::Flag},
      {"f b r 30", "flag b r 30", {30.0, 39.0}, LandmarkKind::Flag},
      {"f b r 40", "flag b r 40", {40.0, 39.0}, LandmarkKind::Flag},
      {"f b r 50", "flag b r 50", {50.0, 39.0}, LandmarkKind::Flag},
      {"f b l 10", "flag b l 10", {-10.0, 39.0}, LandmarkKind::Flag},
      {"f b l 20", "flag b l 20", {-20.0, 39.0}, LandmarkKind::Flag},
      {"f b l 30", "flag b l 30", {-30.0, 39.0}, LandmarkKind::Flag},
      {"f b l 40", "flag b l 40", {-40.0, 39.0}, LandmarkKind::Flag},
      {"f b l 50", "flag b l 50", {-50.0, 39.0}, LandmarkKind::Flag},
      {"f r 0", "flag r 0", {57.5, 0.0}, LandmarkKind::Flag},
      {"f r t 10", "flag r t 10", {57.5, -10.0}, LandmarkKind::Flag},
      {"f r t 20", "flag r t 20", {57.5, -20.0}, LandmarkKind::Flag},
      {"f r t 30", "flag r t 30", {57.5, -30.0}, LandmarkKind::Flag},
      {"f r b 10", "flag r b 10", {57.5, 10.0}, LandmarkKind::Flag},
      {"f r b 20", "flag r b 20", {57.5, 20.0}, LandmarkKind::Flag},
      {"f r b 30", "flag r b 30", {57.5, 30.0}, LandmarkKind::Flag},
      {"f l 0", "flag l 0", {-57.5, 0.0}, LandmarkKind::Flag},
      {"f l t 10", "flag l t 10", {-57.5, -10.0}, LandmarkKind::Flag},
      {"f l t 20", "flag l t 20", {-57.5, -20.0}, LandmarkKind::Flag},
      {"f l t 30", "flag l t 30", {-57.5, -30.0}, LandmarkKind::Flag},
      {"f l b 10", "flag l b 10", {-57.5, 10.0}, LandmarkKind::Flag},
      {"f l b 20", "flag l b 20", {-57.5, 20.0}, LandmarkKind::Flag},
      {"f l b 30", "flag l b 30", {-57.5, 30.0}, LandmarkKind::Flag},
  }};
  return table;
}

const std::array<Line, 4>& line_table() {
  static const std::array<Line, 4> table = {{
      {"l l", "line l", {-52.5, -34.0}, {-52.5, 34.0}},
      {"l r", "line r", {52.5, -34.0}, {52.5, 34.0}},
      {"l t", "line t", {-52.5, -34.0}, {52.5, -34.0}},
      {"l b", "line b", {-52.5, 34.0}, {52.5, 34.0}},
  }};
  return table;
}

}  // namespace

std::span<const Landmark> landmarks() { return landmark_table(); }

std::span<const Line> lines() { return line_table(); }

const Landmark* find_landmark(std::string_view name) {
  const auto& table = landmark_table();
  const auto it = std::find_if(table.begin(), table.end(),
                               [name](const Landmark& landmark) { return landmark.name == name; });
  return it == table.end() ? nullptr : &*it;
}

const Line* find_line(std::string_view name) {
  const auto& table = line_table();
  const auto it =
      std::find_if(table.begin(), table.end(), [name](const Line& line) { return line.name == name; });
  return it == table.end() ? nullptr : &*it;
}

}  // namespace hamr::rcss::geometry
