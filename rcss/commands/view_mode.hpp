#pragma once

#include <optional>
#include <string_view>

namespace hamr::rcss::commands {

// The width of a player's view cone (`change_view`, `sense_body` view_mode).
enum class ViewWidth { Narrow, Normal, Wide };

// The quality of a player's view (`high` carries distances, `low` only
// directions).
enum class ViewQuality { High, Low };

// The full width of the view cone, degrees, for a player in synch-see mode
// (every v18+ client): ⅔, 4⁄3 and 2 times the server's `visible_angle` for
// narrow, normal and wide.
double synch_see_view_angle(double visible_angle, ViewWidth width);

// Wire names: "narrow", "normal", "wide"; "high", "low".
std::string_view to_string(ViewWidth width);
std::string_view to_string(ViewQuality quality);

// The value named `name`, or nothing for any other text.
std::optional<ViewWidth> view_width_from_string(std::string_view name);
std::optional<ViewQuality> view_quality_from_string(std::string_view name);

}  // namespace hamr::rcss::commands
