#pragma once

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace hamr::test_support {

// A child process for whole-match tests: started with posix_spawn, its
// stdout captured through a pipe and read line by line; stderr is inherited.
// Its exit is watched through a pidfd, so wait() honours its timeout (0
// polls once) even while the child keeps stdout open. The destructor kills
// (SIGKILL) and reaps a child that is still running, so a failing test never
// leaves processes behind. Not thread-safe.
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
  // for signal N), or nothing if it is still running. A zero timeout checks
  // once without blocking. What the child prints meanwhile is kept for
  // read_line() and read_rest(), so a chatty child cannot block on a full
  // pipe while we wait.
  std::optional<int> wait(std::chrono::milliseconds timeout);

  // Sends `signal` to the child.
  void signal(int signal);

 private:
  ChildProcess(pid_t pid, int out);

  // Reaps the child if it has exited (or, with `block`, once it exits).
  bool reap(bool block);
  // Reads what is available on stdout into buffer_; closes it at end of file.
  void drain_once();

  pid_t pid_ = -1;
  int out_ = -1;
  // Readable once the child has exited; -1 when the kernel has no pidfd.
  int exit_fd_ = -1;
  std::string buffer_;
  std::optional<int> status_;
};

}  // namespace hamr::test_support
