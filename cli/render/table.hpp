#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace hamr::cli::render {

// A text table with aligned columns: a header row, then rows, cells
// separated by two spaces, no trailing blanks. Columns are left-aligned
// unless align_right() says otherwise (numbers). Widths count UTF-8 code
// points. A value type; not thread-safe.
class Table {
 public:
  explicit Table(std::vector<std::string> headers);

  // Appends a row; missing cells are empty, extra cells are dropped.
  void add_row(std::vector<std::string> cells);
  // Right-aligns column `column` (header included).
  void align_right(std::size_t column);

  [[nodiscard]] bool empty() const { return rows_.empty(); }
  // The header and every row, each ending with '\n'.
  [[nodiscard]] std::string render() const;

 private:
  std::vector<std::string> headers_;
  std::vector<std::vector<std::string>> rows_;
  std::vector<bool> right_;
};

// The number of UTF-8 code points in `text` (its width on a terminal for
// the text hamrctl prints).
[[nodiscard]] std::size_t display_width(const std::string& text);

}  // namespace hamr::cli::render
