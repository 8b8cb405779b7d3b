#include "tests/support/test_team.hpp"

#include <poll.h>

#include <algorithm>

namespace hamr::test_support {

TestTeam::TestTeam(Options options) : options_(std::move(options)) {}

bool TestTeam::run() {
  using std::chrono::milliseconds;
  // Connect one by one so uniform numbers follow the order (goalie = 1).
  for (int i = 0; i < options_.players; ++i) {
    Member member{ScriptedPlayer(options_.team, i == 0),
                  std::make_unique<UdpClient>(options_.port)};
    member.socket->send(member.brain.init_message());
    bool connected = false;
    const auto deadline = std::chrono::steady_clock::now() + milliseconds(5000);
    while (!connected && std::chrono::steady_clock::now() < deadline) {
      const auto text = member.socket->receive(milliseconds(500));
      if (!text) {
        member.socket->send(member.brain.init_message());
        continue;
      }
      if (text->starts_with("(error")) {
        return false;
      }
      (void)member.brain.on_message(*text);
      connected = member.brain.connected();
    }
    if (!connected) {
      return false;
    }
    members_.push_back(std::move(member));
  }

  std::vector<pollfd> descriptors;
  for (const auto& member : members_) {
    descriptors.push_back(pollfd{member.socket->native_handle(), POLLIN, 0});
  }
  for (;;) {
    const bool all_done = std::all_of(members_.begin(), members_.end(),
                                      [](const Member& m) { return m.brain.finished(); });
    if (all_done) {
      return true;
    }
    for (auto& descriptor : descriptors) {
      descriptor.revents = 0;
    }
    const int ready = ::poll(descriptors.data(), descriptors.size(),
                             static_cast<int>(options_.idle_timeout.count()));
    if (ready <= 0) {
      return false;
    }
    for (std::size_t i = 0; i < members_.size(); ++i) {
      if ((descriptors[i].revents & POLLIN) == 0) {
        continue;
      }
      Member& member = members_[i];
      // Drain everything queued on this socket without blocking.
      while (const auto text = member.socket->receive(milliseconds(0))) {
        if (member.brain.finished()) {
          continue;
        }
        if (auto reply = member.brain.on_message(*text); reply && !reply->empty()) {
          member.socket->send(*reply);
        }
        if (options_.announce != nullptr && !half_time_announced_ &&
            member.brain.play_mode() == "half_time") {
          half_time_announced_ = true;
          *options_.announce << options_.team << ": half_time at cycle "
                             << member.brain.cycles_seen() << std::endl;
        }
      }
    }
  }
}

int TestTeam::cycles_seen() const {
  int cycles = 0;
  for (const auto& member : members_) {
    cycles = std::max(cycles, member.brain.cycles_seen());
  }
  return cycles;
}

}  // namespace hamr::test_support
