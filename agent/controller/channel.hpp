#pragma once

#include <array>
#include <cstddef>
#include <string_view>

namespace hamr::agent::controller {

// An actuator channel: the server accepts one command per channel per cycle
// (body: dash/turn/kick/tackle/catch/move; neck: turn_neck; view:
// change_view; say; point: pointto). Arbiters merge actions channel by channel.
enum class Channel { Body, Neck, View, Say, Point };

inline constexpr std::size_t kChannelCount = 5;

inline constexpr std::array<Channel, kChannelCount> kChannels = {
    Channel::Body, Channel::Neck, Channel::View, Channel::Say, Channel::Point};

inline constexpr std::size_t channel_index(Channel channel) { return static_cast<std::size_t>(channel); }

// "body", "neck", "view", "say" or "point".
std::string_view to_string(Channel channel);

}  // namespace hamr::agent::controller
