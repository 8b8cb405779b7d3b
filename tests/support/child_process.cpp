#include "tests/support/child_process.hpp"

#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>

extern char** environ;

namespace hamr::test_support {

std::optional<ChildProcess> ChildProcess::spawn(const std::vector<std::string>& argv) {
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0) {
    return std::nullopt;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, pipe_fds[0]);
  posix_spawn_file_actions_addclose(&actions, pipe_fds[1]);
  std::vector<char*> args;
  for (const auto& arg : argv) {
    args.push_back(const_cast<char*>(arg.c_str()));
  }
  args.push_back(nullptr);
  pid_t pid = -1;
  const int error = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(pipe_fds[1]);
  if (error != 0) {
    ::close(pipe_fds[0]);
    return std::nullopt;
  }
  return ChildProcess(pid, pipe_fds[0]);
}

ChildProcess::ChildProcess(pid_t pid, int out)
    : pid_(pid), out_(out), exit_fd_(static_cast<int>(::syscall(SYS_pidfd_open, pid, 0))) {}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept
    : pid_(other.pid_), out_(other.out_), exit_fd_(other.exit_fd_),
      buffer_(std::move(other.buffer_)), status_(other.status_) {
  other.pid_ = -1;
  other.out_ = -1;
  other.exit_fd_ = -1;
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0 && !status_) {
    ::kill(pid_, SIGKILL);
    int status = 0;
    ::waitpid(pid_, &status, 0);
  }
  if (out_ >= 0) {
    ::close(out_);
  }
  if (exit_fd_ >= 0) {
    ::close(exit_fd_);
  }
}

std::optional<std::string> ChildProcess::read_line(std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (const auto newline = buffer_.find('\n'); newline != std::string::npos) {
      std::string line = buffer_.substr(0, newline);
      buffer_.erase(0, newline + 1);
      return line;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0 || out_ < 0) {
      return std::nullopt;
    }
    pollfd descriptor{out_, POLLIN, 0};
    if (::poll(&descriptor, 1, static_cast<int>(left.count())) <= 0) {
      return std::nullopt;
    }
    char chunk[4096];
    const auto bytes = ::read(out_, chunk, sizeof chunk);
    if (bytes <= 0) {
      return std::nullopt;
    }
    buffer_.append(chunk, static_cast<std::size_t>(bytes));
  }
}

std::string ChildProcess::read_rest(std::chrono::milliseconds timeout) {
  std::string out;
  while (auto line = read_line(timeout)) {
    out += *line;
    out.push_back('\n');
  }
  out += buffer_;
  buffer_.clear();
  return out;
}

std::optional<int> ChildProcess::wait(std::chrono::milliseconds timeout) {
  if (status_) {
    return status_;
  }
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (reap(false)) {
      return status_;
    }
    const auto left = std::max<long long>(
        0, std::chrono::duration_cast<std::chrono::milliseconds>(
               deadline - std::chrono::steady_clock::now())
               .count());
    pollfd descriptors[2];
    nfds_t count = 0;
    if (exit_fd_ >= 0) {
      descriptors[count++] = pollfd{exit_fd_, POLLIN, 0};
    }
    const nfds_t out_index = count;
    if (out_ >= 0) {
      descriptors[count++] = pollfd{out_, POLLIN, 0};
    }
    if (count == 0) {
      // No pidfd and stdout already at end of file: the child is exiting,
      // only a blocking reap is left.
      return reap(true) ? status_ : std::nullopt;
    }
    const int ready = ::poll(descriptors, count, static_cast<int>(left));
    if (ready < 0 && errno != EINTR) {
      return std::nullopt;
    }
    if (out_ >= 0 && ready > 0 && descriptors[out_index].revents != 0) {
      drain_once();
    }
    if (exit_fd_ < 0 && out_ < 0) {
      continue;
    }
    if (ready == 0 || left == 0) {
      return reap(false) ? status_ : std::nullopt;
    }
  }
}

bool ChildProcess::reap(bool block) {
  int status = 0;
  if (pid_ <= 0 || ::waitpid(pid_, &status, block ? 0 : WNOHANG) != pid_) {
    return false;
  }
  status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return true;
}

void ChildProcess::drain_once() {
  char chunk[4096];
  const auto bytes = ::read(out_, chunk, sizeof chunk);
  if (bytes > 0) {
    buffer_.append(chunk, static_cast<std::size_t>(bytes));
  } else if (bytes == 0 || errno != EINTR) {
    ::close(out_);
    out_ = -1;
  }
}

void ChildProcess::signal(int signal) {
  if (pid_ > 0 && !status_) {
    ::kill(pid_, signal);
  }
}

}  // namespace hamr::test_support
