// Fuzzes everything else hamr-sim parses from the network: the first
// datagram on each well-known port (player/monitor init, trainer init, online
// coach init) and the trainer, online coach and monitor command parsers.
// Each either fails with an rcssserver error token or yields a command whose
// canonical text parses back to the same command.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "rcss/commands/init_message.hpp"
#include "rcss/commands/monitor_command.hpp"
#include "rcss/commands/online_coach_command.hpp"
#include "rcss/commands/trainer_command.hpp"

namespace {

template <typename Parse>
void check_round_trip(std::string_view text, Parse parse) {
  auto parsed = parse(text);
  if (!parsed) {
    if (parsed.error().token.empty()) {
      std::abort();
    }
    return;
  }
  auto again = parse(to_string(*parsed));
  if (!again || !(*again == *parsed)) {
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace cmd = hamr::rcss::commands;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  (void)cmd::parse_player_port_init(text);
  (void)cmd::parse_trainer_init(text);
  (void)cmd::parse_online_coach_init(text);
  check_round_trip(text, [](std::string_view t) { return cmd::parse_trainer_command(t); });
  check_round_trip(text, [](std::string_view t) { return cmd::parse_online_coach_command(t); });
  check_round_trip(text, [](std::string_view t) { return cmd::parse_monitor_command(t); });
  return 0;
}
