#include "agent/controller/action.hpp"

namespace hamr::agent::controller {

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

std::vector<rcss::commands::PlayerCommand> Action::commands() const {
  std::vector<rcss::commands::PlayerCommand> out;
  if (body) {
    std::visit([&out](const auto& command) { out.emplace_back(command); }, *body);
  }
  if (neck) {
    out.emplace_back(*neck);
  }
  if (view) {
    out.emplace_back(*view);
  }
  if (say) {
    out.emplace_back(*say);
  }
  if (point) {
    out.emplace_back(*point);
  }
  return out;
}

std::string Action::to_rcss() const {
  std::string out;
  for (const auto& command : commands()) {
    out += rcss::commands::to_string(command);
  }
  return out;
}

}  // namespace hamr::agent::controller
