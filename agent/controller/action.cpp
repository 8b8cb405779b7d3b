#include "agent/controller/action.hpp"

#include "rcss/format/number.hpp"

#include <type_traits>

namespace hamr::agent::controller {

namespace {

using rcss::format::append_number;

void append_body(std::string& out, const BodyCommand& command) {
  std::visit(
      [&out](const auto& c) {
        using T = std::decay_t<decltype(c)>;
        if constexpr (std::is_same_v<T, Dash>) {
          out += "(dash ";
          append_number(out, c.power);
          out += ' ';
          append_number(out, c.direction);
        } else if constexpr (std::is_same_v<T, Turn>) {
          out += "(turn ";
          append_number(out, c.moment);
        } else if constexpr (std::is_same_v<T, Kick>) {
          out += "(kick ";
          append_number(out, c.power);
          out += ' ';
          append_number(out, c.direction);
        } else if constexpr (std::is_same_v<T, Tackle>) {
          out += "(tackle ";
          append_number(out, c.direction);
          if (c.foul) {
            out += " on";
          }
        } else if constexpr (std::is_same_v<T, Catch>) {
          out += "(catch ";
          append_number(out, c.direction);
        } else {
          out += "(move ";
          append_number(out, c.x);
          out += ' ';
          append_number(out, c.y);
        }
        out += ')';
      },
      command);
}

std::string_view width_name(ViewWidth width) {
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

}  // namespace

bool Action::has(Channel channel) const {
  switch (channel) {
    case Channel::Body:
      return body.has_value();
    case Channel::Neck:
      return neck.has_value();
    case Channel::View:
      return view.has_value();
    case Channel::Say:
      return say.has_value();
    case Channel::Point:
      return point.has_value();
  }
  return false;
}

bool Action::empty() const {
  for (const Channel channel : kChannels) {
    if (has(channel)) {
      return false;
    }
  }
  return true;
}

void Action::take(Channel channel, const Action& other) {
  switch (channel) {
    case Channel::Body:
      body = other.body;
      return;
    case Channel::Neck:
      neck = other.neck;
      return;
    case Channel::View:
      view = other.view;
      return;
    case Channel::Say:
      say = other.say;
      return;
    case Channel::Point:
      point = other.point;
      return;
  }
}

std::string Action::to_rcss() const {
  std::string out;
  if (body) {
    append_body(out, *body);
  }
  if (neck) {
    out += "(turn_neck ";
    append_number(out, neck->angle);
    out += ')';
  }
  if (view) {
    out += "(change_view ";
    out += width_name(view->width);
    out += view->quality == ViewQuality::High ? " high)" : " low)";
  }
  if (point) {
    if (const auto* to = std::get_if<PointTo>(&*point)) {
      out += "(pointto ";
      append_number(out, to->distance);
      out += ' ';
      append_number(out, to->direction);
      out += ')';
    } else {
      out += "(pointto off)";
    }
  }
  if (say) {
    out += "(say \"";
    out += say->text;
    out += "\")";
  }
  return out;
}

}  // namespace hamr::agent::controller
