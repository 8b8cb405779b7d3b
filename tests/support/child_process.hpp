#pragma once

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace hamr::test_support {

// A child process for whole-match tests: started with posix_spawn, its
// stdout captured through a pipe and read line by line; stderr is inherited.
// The destructor kills (SIGKILL) and reaps a child that is still running, so
// a failing test never leaves processes behind. Not thread-safe.
class ChildProcess {
 public:
  // Starts `argv[0]` with `argv`. Returns nothing if the program could not
  // be started.
  static std::optional<ChildProcess> spawn(const std::vector<std::string>& argv);

  ChildProcess(ChildProcess&& other) noexcept;
  ChildProcess& operator=(ChildProcess&&) = delete;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ~ChildProcess();

  // The next line of the child's stdout (without '\n'), or nothing when
  // `timeout` passed or the child closed its stdout.
  std::optional<std::string> read_line(std::chrono::milliseconds timeout);

  // Everything the child printed so far that read_line() has not returned,
  // up to end of file or `timeout`.
  std::string read_rest(std::chrono::milliseconds timeout);

  // Waits up to `timeout` for the child to exit; its exit status (128 + N
  // for signal N), or nothing if it is still running.
  std::optional<int> wait(std::chrono::milliseconds timeout);

  // Sends `signal` to the child.
  void signal(int signal);

 private:
  ChildProcess(pid_t pid, int out);

  pid_t pid_ = -1;
  int out_ = -1;
  std::string buffer_;
  std::optional<int> status_;
};

}  // namespace hamr::test_support
