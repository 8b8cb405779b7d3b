#pragma once

#include <string>

namespace hamr::rcss::sensors {

// Why a server message could not be read: a short human-readable reason
// (for logs; not part of the protocol). A plain value type.
struct SensorError {
  std::string message;
  friend bool operator==(const SensorError&, const SensorError&) = default;
};

}  // namespace hamr::rcss::sensors
