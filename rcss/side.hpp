#pragma once

#include <string_view>

namespace hamr::rcss {

// The side of the pitch a team starts on. The left team attacks +x. The
// numeric value is the mirroring sign rcssserver uses for absolute inputs
// such as `(move X Y)`.
enum class Side { Left = 1, Right = -1 };

inline constexpr double sign(Side side) { return side == Side::Left ? 1.0 : -1.0; }
inline constexpr Side opposite(Side side) { return side == Side::Left ? Side::Right : Side::Left; }
inline constexpr char side_char(Side side) { return side == Side::Left ? 'l' : 'r'; }
// 0 for Left, 1 for Right: an index into per-team arrays.
inline constexpr int side_index(Side side) { return side == Side::Left ? 0 : 1; }

}  // namespace hamr::rcss
