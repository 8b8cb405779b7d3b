#include "cli/watch/terminal_keys.hpp"

#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>

namespace hamr::cli::watch {
namespace {

// The terminal's settings before the reader changed them, for the signal
// handler (which may only touch what is set before it is installed).
termios saved_settings;

void restore_and_reraise(int signal) {
  tcsetattr(STDIN_FILENO, TCSANOW, &saved_settings);
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

class TerminalKeys final : public KeyReader {
 public:
  TerminalKeys() {
    termios raw = saved_settings;
    raw.c_lflag &= ~static_cast<tcflag_t>(ICANON | ECHO);
    raw.c_cc[VMIN] = 0;
    raw.c_cc[VTIME] = 0;
    previous_int_ = std::signal(SIGINT, restore_and_reraise);
    previous_term_ = std::signal(SIGTERM, restore_and_reraise);
    tcsetattr(STDIN_FILENO, TCSANOW, &raw);
  }

  ~TerminalKeys() override {
    tcsetattr(STDIN_FILENO, TCSANOW, &saved_settings);
    std::signal(SIGINT, previous_int_);
    std::signal(SIGTERM, previous_term_);
  }

  TerminalKeys(const TerminalKeys&) = delete;
  TerminalKeys& operator=(const TerminalKeys&) = delete;

  std::optional<char> wait(std::chrono::steady_clock::duration timeout) override {
    const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(timeout).count();
    pollfd in{STDIN_FILENO, POLLIN, 0};
    if (poll(&in, 1, static_cast<int>(std::max<long long>(0, ms))) <= 0) {
      return std::nullopt;
    }
    char key = 0;
    return read(STDIN_FILENO, &key, 1) == 1 ? std::optional<char>(key) : std::nullopt;
  }

 private:
  void (*previous_int_)(int) = SIG_DFL;
  void (*previous_term_)(int) = SIG_DFL;
};

}  // namespace

std::unique_ptr<KeyReader> open_terminal_keys() {
  if (isatty(STDIN_FILENO) != 1 || tcgetattr(STDIN_FILENO, &saved_settings) != 0) {
    return nullptr;
  }
  return std::make_unique<TerminalKeys>();
}

}  // namespace hamr::cli::watch
