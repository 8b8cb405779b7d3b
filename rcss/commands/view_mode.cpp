#include "rcss/commands/view_mode.hpp"

namespace hamr::rcss::commands {

double synch_see_view_angle(double visible_angle, ViewWidth width) {
  switch (width) {
    case ViewWidth::Narrow:
      return visible_angle * 2.0 / 3.0;
    case ViewWidth::Normal:
      return visible_angle * 4.0 / 3.0;
    case ViewWidth::Wide:
      return visible_angle * 2.0;
  }
  return visible_angle;
}

std::string_view to_string(ViewWidth width) {
  switch (width) {
    case ViewWidth::Narrow:
      return "narrow";
    case ViewWidth::Normal:
      return "normal";
    case ViewWidth::Wide:
      return "wide";
  }
  return "normal";
}

std::string_view to_string(ViewQuality quality) {
  return quality == ViewQuality::Low ? "low" : "high";
}

std::optional<ViewWidth> view_width_from_string(std::string_view name) {
  if (name == "narrow") {
    return ViewWidth::Narrow;
  }
  if (name == "normal") {
    return ViewWidth::Normal;
  }
  if (name == "wide") {
    return ViewWidth::Wide;
  }
  return std::nullopt;
}

std::optional<ViewQuality> view_quality_from_string(std::string_view name) {
  if (name == "high") {
    return ViewQuality::High;
  }
  if (name == "low") {
    return ViewQuality::Low;
  }
  return std::nullopt;
}

}  // namespace hamr::rcss::commands
