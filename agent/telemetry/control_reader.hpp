#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace hamr::agent::telemetry {

// Reads control lines from a file descriptor (the robot's stdin) on a thread
// of its own, so the decision loop never waits for the manager: the loop
// takes whatever lines arrived with take_lines() once a cycle. The thread
// waits in poll(2) on the descriptor and on a wake-up pipe, so the
// destructor can stop it at once even when no line comes. End of file just
// ends reading (a robot without a manager keeps playing). Lines longer than
// kMaxLine are cut and kept as their first kMaxLine bytes, which then fail
// to parse and are reported. Owns the thread and the pipe, not `fd`.
// take_lines() is thread-safe.
class ControlReader {
 public:
  static constexpr std::size_t kMaxLine = 65536;

  explicit ControlReader(int fd);
  ControlReader(const ControlReader&) = delete;
  ControlReader& operator=(const ControlReader&) = delete;
  ~ControlReader();

  // The complete lines (without '\n') read since the last call, in order.
  [[nodiscard]] std::vector<std::string> take_lines();
  // The same, after reading what the descriptor holds right now on the
  // caller's thread: every line written before this call is among them,
  // whether or not the reader thread has come to it. The robot loop calls it
  // just before a decision, so a line the manager wrote before the server
  // sent the cycle is applied in that cycle's decision whatever the timing.
  [[nodiscard]] std::vector<std::string> take_lines_now();
  // True once the descriptor reached end of file (or failed).
  [[nodiscard]] bool at_end() const;
  // Waits up to `timeout` until a line is ready or reading ended; true
  // when a line is ready. For callers with nothing else to do (tests).
  bool wait(std::chrono::milliseconds timeout);

 private:
  void run();
  // Reads and splits what `fd_` holds now, without waiting (read_mutex_
  // held); false at end of file or on an error.
  bool read_available();

  int fd_;
  int wake_[2] = {-1, -1};
  // Held while reading fd_, by the thread or take_lines_now(): one reader
  // at a time, and `partial_` is theirs.
  std::mutex read_mutex_;
  std::string partial_;
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::vector<std::string> lines_;
  bool at_end_ = false;
  std::thread reader_;
};

}  // namespace hamr::agent::telemetry
