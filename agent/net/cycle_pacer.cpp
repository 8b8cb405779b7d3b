#include "agent/net/cycle_pacer.hpp"

namespace hamr::agent::net {

bool CyclePacer::on_message(const rcss::sensors::ServerMessage& message) {
  if (std::holds_alternative<rcss::sensors::Think>(message)) {
    synchronous_ = true;
    return true;
  }
  return !synchronous_ && std::holds_alternative<rcss::sensors::SenseBody>(message);
}

}  // namespace hamr::agent::net
