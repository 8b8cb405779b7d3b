#pragma once

#include <memory>
#include <string>

namespace hamr::server::net {

// One text frame published through the EventHub. The text is shared by
// every session it goes to (one allocation per publish, not per client).
// `droppable` messages (e.g. field frames, superseded by the next one) are
// the first a slow client loses; the others are kept up to a hard cap.
// `telemetry_kind` is a telemetry message's event kind ("bid", "utility"),
// which a subscription may filter on; empty for every other message.
struct HubMessage {
  std::shared_ptr<const std::string> text;
  bool droppable = false;
  std::string telemetry_kind;

  // A message holding a copy of `text`.
  [[nodiscard]] static HubMessage make(std::string text, bool droppable = false,
                                       std::string telemetry_kind = {}) {
    return HubMessage{std::make_shared<const std::string>(std::move(text)), droppable,
                      std::move(telemetry_kind)};
  }
};

}  // namespace hamr::server::net
