#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace hamr::cli::watch {

// Draws the pitch of a stream frame as text, to scale: 105 x 68 m onto
// kColumns x kRows characters (about 1.4 m a column and 2.8 m a row, so a
// terminal cell's 1:2 shape keeps the pitch's proportions), with the touch
// and goal lines, halfway line, centre circle, penalty and goal areas, and
// the goals one column outside the goal lines. Players are drawn at their
// position as their uniform number; the ball as 'o', on top.
//
// Colour mode: left team bold yellow, right team bold cyan, goalies in
// reverse video, lines green. Plain mode (no escape codes at all): the left
// team as digits, the right team as letters a..k (a = 1), goalies 'G' (left)
// and 'g' (right). Stateless; thread-safe.
class FieldRenderer {
 public:
  static constexpr int kColumns = 77;
  static constexpr int kRows = 25;
  // Pitch columns plus one goal column on each side.
  static constexpr int kWidth = kColumns + 2;

  // The field for `frame` (its "ball" and "players"; absent players are
  // not drawn), kRows lines of kWidth cells, each line ending with '\n'.
  [[nodiscard]] std::string render(const nlohmann::json& frame, bool color) const;

  // The cell column and row of a pitch point (metres, +x to the right goal,
  // +y down), clamped to the drawing.
  [[nodiscard]] static int column_of(double x);
  [[nodiscard]] static int row_of(double y);
};

}  // namespace hamr::cli::watch
