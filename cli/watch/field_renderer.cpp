#include "cli/watch/field_renderer.hpp"

#include <algorithm>
#include <cmath>

#include "rcss/geometry/angles.hpp"
#include "rcss/geometry/field.hpp"

namespace hamr::cli::watch {
namespace {

namespace geometry = rcss::geometry;

enum class Ink { Blank, Line, Left, Right, LeftGoalie, RightGoalie, Ball };

struct Cell {
  char glyph = ' ';
  Ink ink = Ink::Blank;
};

using Grid = std::vector<std::vector<Cell>>;

const char* escape_of(Ink ink) {
  switch (ink) {
    case Ink::Line:
      return "\x1b[32m";
    case Ink::Left:
      return "\x1b[1;33m";
    case Ink::Right:
      return "\x1b[1;36m";
    case Ink::LeftGoalie:
      return "\x1b[1;7;33m";
    case Ink::RightGoalie:
      return "\x1b[1;7;36m";
    case Ink::Ball:
      return "\x1b[1;37m";
    case Ink::Blank:
      break;
  }
  return "";
}

void put(Grid& grid, int column, int row, char glyph, Ink ink) {
  if (row >= 0 && row < FieldRenderer::kRows && column >= 0 && column < FieldRenderer::kWidth) {
    grid[static_cast<std::size_t>(row)][static_cast<std::size_t>(column)] = {glyph, ink};
  }
}

void horizontal(Grid& grid, double x0, double x1, double y) {
  const int row = FieldRenderer::row_of(y);
  for (int c = FieldRenderer::column_of(x0); c <= FieldRenderer::column_of(x1); ++c) {
    put(grid, c, row, '-', Ink::Line);
  }
}

void vertical(Grid& grid, double x, double y0, double y1) {
  const int column = FieldRenderer::column_of(x);
  for (int r = FieldRenderer::row_of(y0); r <= FieldRenderer::row_of(y1); ++r) {
    put(grid, column, r, '|', Ink::Line);
  }
}

// An axis-aligned box with corners '+'.
void box(Grid& grid, double x0, double x1, double y0, double y1) {
  horizontal(grid, x0, x1, y0);
  horizontal(grid, x0, x1, y1);
  vertical(grid, x0, y0, y1);
  vertical(grid, x1, y0, y1);
  for (const double x : {x0, x1}) {
    for (const double y : {y0, y1}) {
      put(grid, FieldRenderer::column_of(x), FieldRenderer::row_of(y), '+', Ink::Line);
    }
  }
}

Grid pitch() {
  Grid grid(FieldRenderer::kRows, std::vector<Cell>(FieldRenderer::kWidth));
  const double hx = geometry::kPitchHalfLength;
  const double hy = geometry::kPitchHalfWidth;
  // The centre circle first: the lines drawn after it win shared cells.
  for (int degree = 0; degree < 360; degree += 3) {
    const double a = degree * geometry::kDegToRad;
    put(grid, FieldRenderer::column_of(geometry::kCenterCircleRadius * std::cos(a)),
        FieldRenderer::row_of(geometry::kCenterCircleRadius * std::sin(a)), '.', Ink::Line);
  }
  for (const double side : {-1.0, 1.0}) {
    const double line = side * hx;
    const double penalty = side * (hx - geometry::kPenaltyAreaLength);
    const double goal_area = side * (hx - geometry::kGoalAreaLength);
    box(grid, std::min(line, penalty), std::max(line, penalty), -geometry::kPenaltyAreaWidth / 2,
        geometry::kPenaltyAreaWidth / 2);
    box(grid, std::min(line, goal_area), std::max(line, goal_area), -geometry::kGoalAreaWidth / 2,
        geometry::kGoalAreaWidth / 2);
  }
  box(grid, -hx, hx, -hy, hy);
  vertical(grid, 0.0, -hy, hy);
  put(grid, FieldRenderer::column_of(0.0), FieldRenderer::row_of(-hy), '+', Ink::Line);
  put(grid, FieldRenderer::column_of(0.0), FieldRenderer::row_of(hy), '+', Ink::Line);
  for (int r = FieldRenderer::row_of(-geometry::kGoalWidth / 2);
       r <= FieldRenderer::row_of(geometry::kGoalWidth / 2); ++r) {
    put(grid, 0, r, '[', Ink::Line);
    put(grid, FieldRenderer::kWidth - 1, r, ']', Ink::Line);
  }
  return grid;
}

// A player's glyphs: the uniform number in colour mode; in plain mode the
// left team's number, the right team's letter, or a goalie's G / g.
std::string glyphs_of(int unum, bool left, bool goalie, bool color) {
  if (color || (left && !goalie)) {
    return std::to_string(unum);
  }
  char glyph = 'a';
  if (goalie) {
    glyph = left ? 'G' : 'g';
  } else {
    glyph = static_cast<char>('a' + std::clamp(unum, 1, 26) - 1);
  }
  return std::string(1, glyph);
}

// One pitch made once: the lines never change.
const Grid& empty_pitch() {
  static const Grid grid = pitch();
  return grid;
}

}  // namespace

int FieldRenderer::column_of(double x) {
  const double t = (x + geometry::kPitchHalfLength) / geometry::kPitchLength;
  const auto column = 1 + static_cast<int>(std::lround(t * (kColumns - 1)));
  return std::clamp(column, 0, kWidth - 1);
}

int FieldRenderer::row_of(double y) {
  const double t = (y + geometry::kPitchHalfWidth) / geometry::kPitchWidth;
  return std::clamp(static_cast<int>(std::lround(t * (kRows - 1))), 0, kRows - 1);
}

std::string FieldRenderer::render(const nlohmann::json& frame, bool color) const {
  Grid grid = empty_pitch();
  const auto players =
      frame.is_object() ? frame.value("players", nlohmann::json::array()) : nlohmann::json::array();
  if (players.is_array()) {
    for (const auto& player : players) {
      if (!player.is_object() || !player.contains("x") || !player.contains("y") ||
          !player["x"].is_number() || !player["y"].is_number()) {
        continue;
      }
      const bool left = player.value("side", "") == "left";
      const bool goalie = player.value("goalie", false);
      const int unum = player.value("unum", 0);
      const std::string glyphs = glyphs_of(unum, left, goalie, color);
      const Ink ink =
          left ? (goalie ? Ink::LeftGoalie : Ink::Left) : (goalie ? Ink::RightGoalie : Ink::Right);
      // A two-digit number at the right edge moves left to stay whole.
      const int column =
          std::min(column_of(player["x"].get<double>()), kWidth - static_cast<int>(glyphs.size()));
      const int row = row_of(player["y"].get<double>());
      for (std::size_t i = 0; i < glyphs.size(); ++i) {
        put(grid, column + static_cast<int>(i), row, glyphs[i], ink);
      }
    }
  }
  if (frame.is_object() && frame.contains("ball") && frame["ball"].is_object()) {
    const auto& ball = frame["ball"];
    if (ball.contains("x") && ball.contains("y") && ball["x"].is_number() &&
        ball["y"].is_number()) {
      put(grid, column_of(ball["x"].get<double>()), row_of(ball["y"].get<double>()), 'o',
          Ink::Ball);
    }
  }

  std::string out;
  for (const auto& row : grid) {
    std::string line;
    Ink current = Ink::Blank;
    for (const auto& cell : row) {
      if (color && cell.ink != current) {
        line += "\x1b[0m";
        line += escape_of(cell.ink);
        current = cell.ink;
      }
      line += cell.glyph;
    }
    if (color && current != Ink::Blank) {
      line += "\x1b[0m";
    }
    if (!color) {
      while (!line.empty() && line.back() == ' ') {
        line.pop_back();
      }
    }
    out += line;
    out += '\n';
  }
  return out;
}

}  // namespace hamr::cli::watch
