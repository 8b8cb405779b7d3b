#include "agent/controller/channel.hpp"

namespace hamr::agent::controller {

std::string_view to_string(Channel channel) {
  switch (channel) {
    case Channel::Body:
      return "body";
    case Channel::Neck:
      return "neck";
    case Channel::View:
      return "view";
    case Channel::Say:
      return "say";
    case Channel::Point:
      return "point";
  }
  return "body";
}

}  // namespace hamr::agent::controller
