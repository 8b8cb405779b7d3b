#pragma once

#include <chrono>
#include <memory>
#include <optional>

namespace hamr::cli::watch {

// Single key presses read while a replay plays. Not thread-safe.
class KeyReader {
 public:
  virtual ~KeyReader() = default;
  // Waits up to `timeout` for a key; nullopt when none came.
  [[nodiscard]] virtual std::optional<char> wait(std::chrono::steady_clock::duration timeout) = 0;
};

// The keys of the terminal on stdin: the terminal is switched to reading
// key by key without echo for the reader's life and restored by its
// destructor (and on SIGINT/SIGTERM, which then end the process as they
// would have). Null when stdin is not a terminal. One at a time.
[[nodiscard]] std::unique_ptr<KeyReader> open_terminal_keys();

}  // namespace hamr::cli::watch
