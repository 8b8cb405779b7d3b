#pragma once

#include "rcss/sensors/server_message.hpp"

namespace hamr::agent::net {

// Tells the robot when a cycle's information is complete and it must decide.
// In synchronous mode the server ends every cycle's sensing with `(think)`
// and waits for each player's `(done)`; in real-time mode the cycle boundary
// is the sense_body, which the server sends at the start of every cycle, so
// deciding on it leaves the rest of the 100 ms for the commands to arrive.
// A `(think)` switches a pacer that was told real-time to synchronous (the
// server knows best). A plain value; not synchronised.
class CyclePacer {
 public:
  explicit CyclePacer(bool synchronous) : synchronous_(synchronous) {}

  // Feeds one server message; true when the robot must decide now.
  [[nodiscard]] bool on_message(const rcss::sensors::ServerMessage& message);

  // True when every decision must be followed by `(done)`.
  [[nodiscard]] bool synchronous() const { return synchronous_; }

 private:
  bool synchronous_;
};

}  // namespace hamr::agent::net
