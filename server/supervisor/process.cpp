#include "server/supervisor/process.hpp"

#include <fcntl.h>
#include <linux/close_range.h>
#include <signal.h>
#include <sched.h>
#include <sys/prctl.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <map>
#include <mutex>

#include <boost/asio/post.hpp>
#include <boost/asio/write.hpp>

extern char** environ;

namespace hamr::server::supervisor {

namespace asio = boost::asio;

namespace {

// How long stdout may stay open after the process exited (a grandchild can
// hold it) before the exit is reported anyway.
constexpr std::chrono::milliseconds kDrainAfterExit{500};

// A descriptor closed on scope exit unless released.
class Fd {
 public:
  Fd() = default;
  explicit Fd(int fd) : fd_(fd) {}
  Fd(Fd&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}
  Fd& operator=(Fd&& other) noexcept {
    if (this != &other) {
      reset();
      fd_ = std::exchange(other.fd_, -1);
    }
    return *this;
  }
  ~Fd() { reset(); }
  int get() const { return fd_; }
  int release() { return std::exchange(fd_, -1); }
  void reset() {
    if (fd_ >= 0) {
      ::close(fd_);
      fd_ = -1;
    }
  }

 private:
  int fd_ = -1;
};

tl::unexpected<SpawnError> failure(std::string what) {
  const int error = errno;
  return tl::unexpected(SpawnError{what + ": " + std::strerror(error), error});
}

// A pipe whose both ends are close-on-exec; the child dup2()s the end it needs.
bool make_pipe(Fd& read_end, Fd& write_end) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    return false;
  }
  read_end = Fd(fds[0]);
  write_end = Fd(fds[1]);
  return true;
}

// argv/envp as the exec call wants them, built before fork (the child must
// not allocate).
struct ExecImage {
  std::vector<std::string> env_storage;
  std::vector<char*> argv;
  std::vector<char*> envp;
};

ExecImage build_image(ProcessSpec& spec) {
  ExecImage image;
  std::map<std::string, std::string> env;
  for (char** entry = environ; entry != nullptr && *entry != nullptr; ++entry) {
    const std::string_view text(*entry);
    const auto eq = text.find('=');
    if (eq != std::string_view::npos) {
      env[std::string(text.substr(0, eq))] = std::string(text.substr(eq + 1));
    }
  }
  for (const auto& [name, value] : spec.env) {
    env[name] = value;
  }
  for (const auto& [name, value] : env) {
    image.env_storage.push_back(name + "=" + value);
  }
  for (auto& arg : spec.argv) {
    image.argv.push_back(arg.data());
  }
  image.argv.push_back(nullptr);
  for (auto& entry : image.env_storage) {
    image.envp.push_back(entry.data());
  }
  image.envp.push_back(nullptr);
  return image;
}

// Tells the parent why the child could not exec, and ends the child.
[[noreturn]] void child_failed(int error_fd) {
  const int error = errno;
  [[maybe_unused]] const auto n = ::write(error_fd, &error, sizeof error);
  ::_exit(127);
}

// The child between fork and exec: only async-signal-safe calls. Reports an
// errno through `error_fd` and exits 127 when it cannot exec.
[[noreturn]] void run_child(pid_t parent, int stdin_fd, int stdout_fd, int stderr_fd,
                            int error_fd, const char* cwd, bool batch_scheduling,
                            char* const* argv, char* const* envp) {
  // Own process group, so one kill() reaches everything the child starts.
  ::setpgid(0, 0);
  if (batch_scheduling) {
    // The policy survives exec; a refusal only costs speed.
    const sched_param normal{};
    ::sched_setscheduler(0, SCHED_BATCH, &normal);
  }
  // Die with the manager; if it already died before prctl, the parent is no
  // longer `parent` and the signal would never come.
  if (::prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || ::getppid() != parent) {
    ::_exit(127);
  }
  // The manager ignores SIGPIPE; ignored dispositions survive exec.
  ::signal(SIGPIPE, SIG_DFL);
  sigset_t all;
  ::sigemptyset(&all);
  ::sigprocmask(SIG_SETMASK, &all, nullptr);
  if (::dup2(stdin_fd, 0) < 0 || ::dup2(stdout_fd, 1) < 0 || ::dup2(stderr_fd, 2) < 0) {
    child_failed(error_fd);
  }
  // Whatever the rest of the manager opened without O_CLOEXEC stays out of
  // the child too.
  if (::syscall(SYS_close_range, 3U, ~0U, CLOSE_RANGE_CLOEXEC) != 0) {
    // Kernels before 5.11: sysconf is not async-signal-safe, so a fixed
    // bound (the usual hard limit of open files).
    constexpr int kMaxFd = 1 << 16;
    for (int fd = 3; fd < kMaxFd; ++fd) {
      if (fd != error_fd) {
        ::fcntl(fd, F_SETFD, FD_CLOEXEC);
      }
    }
  }
  if (cwd != nullptr && ::chdir(cwd) != 0) {
    child_failed(error_fd);
  }
  ::execve(argv[0], argv, envp);
  child_failed(error_fd);
}

}  // namespace

tl::expected<std::shared_ptr<Process>, SpawnError> Process::spawn(Executor executor,
                                                                  ProcessSpec spec,
                                                                  LineHandler on_line,
                                                                  ExitHandler on_exit) {
  if (spec.argv.empty()) {
    return tl::unexpected(SpawnError{"empty argv", EINVAL});
  }
  // A robot that closed stdin must cost an EPIPE on the next write, not the
  // manager's life.
  static std::once_flag ignore_sigpipe;
  std::call_once(ignore_sigpipe, [] { ::signal(SIGPIPE, SIG_IGN); });

  Fd stdin_read, stdin_write, stdout_read, stdout_write, error_read, error_write;
  if (!make_pipe(stdin_read, stdin_write) || !make_pipe(stdout_read, stdout_write) ||
      !make_pipe(error_read, error_write)) {
    return failure("pipe");
  }
  if (spec.stdout_to_log && spec.stderr_to_stdout) {
    return tl::unexpected(SpawnError{"stdout_to_log with stderr_to_stdout", EINVAL});
  }
  Fd stderr_fd;
  if (spec.stderr_to_stdout) {
    stderr_fd = Fd(::fcntl(stdout_write.get(), F_DUPFD_CLOEXEC, 0));
  } else if (spec.stderr_log.empty()) {
    stderr_fd = Fd(::open("/dev/null", O_WRONLY | O_CLOEXEC));
  } else {
    stderr_fd = Fd(::open(spec.stderr_log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644));
  }
  if (stderr_fd.get() < 0) {
    return failure(spec.stderr_to_stdout ? std::string("dup")
                   : "open " + (spec.stderr_log.empty() ? std::string("/dev/null")
                                                        : spec.stderr_log.string()));
  }
  Fd stdout_copy_fd;
  if (spec.copy_stdout_to_log && !spec.stderr_log.empty()) {
    stdout_copy_fd = Fd(::open(spec.stderr_log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644));
    if (stdout_copy_fd.get() < 0) {
      return failure("open " + spec.stderr_log.string());
    }
  }
  ExecImage image = build_image(spec);
  const std::string cwd = spec.cwd.string();
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    return failure("fork");
  }
  if (pid == 0) {
    // With stdout_to_log the pipe's write end stays unused: the parent's
    // read end sees the end of file at once.
    const int child_stdout = spec.stdout_to_log ? stderr_fd.get() : stdout_write.get();
    run_child(parent, stdin_read.get(), child_stdout, stderr_fd.get(), error_write.get(),
              cwd.empty() ? nullptr : cwd.c_str(), spec.batch_scheduling, image.argv.data(),
              image.envp.data());
  }
  // Also from this side, so a kill() right after spawn() reaches the group
  // even if the child has not run setpgid yet.
  ::setpgid(pid, pid);
  stdin_read.reset();
  stdout_write.reset();
  stderr_fd.reset();
  error_write.reset();
  int child_errno = 0;
  ssize_t n;
  do {
    n = ::read(error_read.get(), &child_errno, sizeof child_errno);
  } while (n < 0 && errno == EINTR);
  if (n > 0) {
    int status = 0;
    ::waitpid(pid, &status, 0);
    errno = child_errno;
    return failure("exec " + spec.argv[0]);
  }
  Fd pidfd(static_cast<int>(::syscall(SYS_pidfd_open, pid, 0)));
  if (pidfd.get() < 0) {
    const auto error = failure("pidfd_open");
    ::kill(-pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    return error;
  }
  auto process = std::make_shared<Process>(Token{}, executor, pid, pidfd.release(),
                                           stdin_write.release(), stdout_read.release(),
                                           stdout_copy_fd.release(), spec.max_line,
                                           spec.read_batching, std::move(on_line),
                                           std::move(on_exit));
  asio::post(process->executor_, [process] { process->start(); });
  return process;
}

Process::Process(Token, Executor executor, pid_t pid, int pidfd, int stdin_fd, int stdout_fd,
                 int stdout_copy_fd, std::size_t max_line,
                 std::chrono::milliseconds read_batching, LineHandler on_line,
                 ExitHandler on_exit)
    : executor_(executor),
      pid_(pid),
      pidfd_(executor, pidfd),
      stdin_(executor, stdin_fd),
      stdout_(executor, stdout_fd),
      stdout_copy_fd_(stdout_copy_fd),
      kill_timer_(executor),
      drain_timer_(executor),
      batch_timer_(executor),
      read_batching_(read_batching),
      max_line_(max_line),
      on_line_(std::move(on_line)),
      on_exit_(std::move(on_exit)) {
  boost::system::error_code ignored;
  stdin_.non_blocking(true, ignored);
  stdout_.non_blocking(true, ignored);
}

Process::~Process() {
  if (stdout_copy_fd_ >= 0) {
    ::close(stdout_copy_fd_);
  }
  if (batched_fd_ >= 0) {
    ::close(batched_fd_);
  }
  if (!status_) {
    // Last reference gone while the child runs (the io_context was torn
    // down): no orphan survives us. Reap it so no zombie stays either.
    ::kill(-pid_, SIGKILL);
    int status = 0;
    ::waitpid(pid_, &status, 0);
  }
}

void Process::start() {
  do_read();
  do_wait_exit();
}

void Process::do_read() {
  stdout_.async_read_some(asio::buffer(chunk_),
                          [self = shared_from_this()](const boost::system::error_code& error,
                                                      std::size_t bytes) {
                            self->on_read(error, bytes);
                          });
}

void Process::on_read(const boost::system::error_code& error, std::size_t bytes) {
  copy_to_log(std::string_view(chunk_.data(), bytes));
  take(std::string_view(chunk_.data(), bytes));
  if (error) {
    // End of file, or the descriptor was closed after the drain.
    end_of_stdout();
    return;
  }
  if (read_batching_.count() > 0 && line_seen_ && !status_) {
    start_batched_reads();
    return;
  }
  do_read();
}

void Process::start_batched_reads() {
  batched_fd_ = stdout_.release();
  // A whole period of waiting first, then the period's grid.
  schedule_batched_read(std::chrono::steady_clock::now() + read_batching_);
}

void Process::schedule_batched_read(std::chrono::steady_clock::time_point after) {
  // The next multiple of the period on the steady clock: every process with
  // this period is read at the same instants, whose timers expire together,
  // so one wake-up of an I/O thread drains them all (a team's robots were
  // 22 wake-ups a period, each a context switch and a timerfd update).
  const auto since = after.time_since_epoch();
  const auto periods = since / read_batching_ + 1;
  batch_timer_.expires_at(std::chrono::steady_clock::time_point(
      std::chrono::duration_cast<std::chrono::steady_clock::duration>(periods * read_batching_)));
  // Cancelled too: by the exit, which wants the rest read now.
  batch_timer_.async_wait(
      [self = shared_from_this()](const boost::system::error_code&) { self->read_batched(); });
}

void Process::read_batched() {
  if (batched_fd_ < 0) {
    return;
  }
  for (;;) {
    const ssize_t bytes = ::read(batched_fd_, chunk_.data(), chunk_.size());
    if (bytes > 0) {
      const std::string_view data(chunk_.data(), static_cast<std::size_t>(bytes));
      copy_to_log(data);
      take(data);
      if (static_cast<std::size_t>(bytes) < chunk_.size() && !status_) {
        // A pipe read returns all it holds up to the size asked: it was
        // empty, and the read that would say so is saved (one system call
        // per robot per period). After the exit, the drain reads to the end.
        schedule_batched_read(std::chrono::steady_clock::now());
        return;
      }
      continue;
    }
    if (bytes < 0 && errno == EINTR) {
      continue;
    }
    if (bytes < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      // Empty for now; after the exit, a grandchild may still hold the pipe
      // open, and the drain timer bounds the wait for it.
      schedule_batched_read(std::chrono::steady_clock::now());
      return;
    }
    end_of_stdout();
    return;
  }
}

void Process::end_of_stdout() {
  if (!line_.empty() && !skipping_ && on_line_) {
    on_line_(line_);
  }
  line_.clear();
  if (batched_fd_ >= 0) {
    ::close(batched_fd_);
    batched_fd_ = -1;
  }
  stdout_done_ = true;
  drain_timer_.cancel();
  finish_if_done();
}

void Process::copy_to_log(std::string_view data) {
  // A local file: a short blocking write. A failed one (a full disk) loses
  // log text, never the lines the handler gets.
  while (stdout_copy_fd_ >= 0 && !data.empty()) {
    const ssize_t written = ::write(stdout_copy_fd_, data.data(), data.size());
    if (written < 0 && errno == EINTR) {
      continue;
    }
    if (written <= 0) {
      return;
    }
    data.remove_prefix(static_cast<std::size_t>(written));
  }
}

void Process::take(std::string_view data) {
  while (!data.empty()) {
    const auto newline = data.find('\n');
    const auto piece = data.substr(0, newline);
    if (!skipping_) {
      if (line_.size() + piece.size() > max_line_) {
        skipping_ = true;
        ++overlong_lines_;
        line_.clear();
      } else {
        line_.append(piece);
      }
    }
    if (newline == std::string_view::npos) {
      return;
    }
    if (!skipping_ && on_line_) {
      line_seen_ = true;
      on_line_(line_);
    }
    skipping_ = false;
    line_.clear();
    data.remove_prefix(newline + 1);
  }
}

void Process::do_wait_exit() {
  pidfd_.async_wait(asio::posix::stream_descriptor::wait_read,
                    [self = shared_from_this()](const boost::system::error_code& error) {
                      self->on_exit_ready(error);
                    });
}

void Process::on_exit_ready(const boost::system::error_code& error) {
  if (error == asio::error::operation_aborted) {
    return;
  }
  int status = 0;
  pid_t reaped;
  do {
    reaped = ::waitpid(pid_, &status, WNOHANG);
  } while (reaped < 0 && errno == EINTR);
  if (reaped == 0) {
    do_wait_exit();
    return;
  }
  ExitStatus exit;
  if (reaped < 0) {
    // Someone else reaped it (a foreign waitpid(-1)): it is gone, how is unknown.
    exit.signal = SIGKILL;
  } else if (WIFEXITED(status)) {
    exit.code = WEXITSTATUS(status);
  } else {
    exit.signal = WTERMSIG(status);
  }
  status_ = exit;
  boost::system::error_code ignored;
  pidfd_.close(ignored);
  batch_timer_.cancel();
  if (!stdout_done_) {
    drain_timer_.expires_after(kDrainAfterExit);
    drain_timer_.async_wait([self = shared_from_this()](const boost::system::error_code& e) {
      if (!e && !self->stdout_done_) {
        if (self->batched_fd_ >= 0) {
          self->end_of_stdout();
          return;
        }
        boost::system::error_code ignore;
        // Cancels the pending read, whose handler then finishes up.
        self->stdout_.close(ignore);
      }
    });
  }
  finish_if_done();
}

void Process::finish_if_done() {
  if (reported_ || !status_ || !stdout_done_) {
    return;
  }
  reported_ = true;
  kill_timer_.cancel();
  write_queue_.clear();
  boost::system::error_code ignored;
  stdin_.close(ignored);
  stdout_.close(ignored);
  running_ = false;
  if (on_exit_) {
    auto handler = std::move(on_exit_);
    on_line_ = nullptr;
    handler(*status_);
  }
}

void Process::write_line(std::string line) {
  line.push_back('\n');
  asio::post(executor_, [self = shared_from_this(), line = std::move(line)]() mutable {
    if (self->stdin_closing_ || !self->stdin_.is_open()) {
      return;
    }
    self->write_queue_.push_back(std::move(line));
    ++self->lines_queued_;
    if (!self->writing_) {
      self->do_write();
    }
  });
}

void Process::after_writes(std::function<void()> then) {
  asio::post(executor_, [self = shared_from_this(), then = std::move(then)]() mutable {
    if (self->lines_done_ == self->lines_queued_) {
      then();
      return;
    }
    self->after_writes_.emplace_back(self->lines_queued_, std::move(then));
  });
}

void Process::lines_taken(std::size_t count) {
  lines_done_ += count;
  while (!after_writes_.empty() && after_writes_.front().first <= lines_done_) {
    auto then = std::move(after_writes_.front().second);
    after_writes_.pop_front();
    then();
  }
}

void Process::close_stdin() {
  asio::post(executor_, [self = shared_from_this()] {
    self->stdin_closing_ = true;
    if (!self->writing_) {
      boost::system::error_code ignored;
      self->stdin_.close(ignored);
    }
  });
}

void Process::do_write() {
  writing_ = true;
  asio::async_write(stdin_, asio::buffer(write_queue_.front()),
                    [self = shared_from_this()](const boost::system::error_code& error,
                                                std::size_t) { self->on_write(error); });
}

void Process::on_write(const boost::system::error_code& error) {
  writing_ = false;
  if (error) {
    // EPIPE: the child stopped reading (or died). Later lines are dropped.
    const std::size_t dropped = write_queue_.size();
    write_queue_.clear();
    stdin_closing_ = true;
    boost::system::error_code ignored;
    stdin_.close(ignored);
    lines_taken(dropped);
    return;
  }
  write_queue_.pop_front();
  lines_taken(1);
  if (!write_queue_.empty()) {
    do_write();
  } else if (stdin_closing_) {
    boost::system::error_code ignored;
    stdin_.close(ignored);
  }
}

void Process::signal_group(int signal) {
  // The group outlives its leader while grandchildren run, so this also
  // reaches them after the leader exited.
  if (::kill(-pid_, signal) != 0 && !status_) {
    ::kill(pid_, signal);
  }
}

void Process::kill() {
  asio::post(executor_, [self = shared_from_this()] { self->signal_group(SIGKILL); });
}

void Process::terminate(std::chrono::milliseconds grace) {
  asio::post(executor_, [self = shared_from_this(), grace] {
    self->signal_group(SIGTERM);
    if (self->reported_) {
      return;
    }
    self->kill_timer_.expires_after(grace);
    self->kill_timer_.async_wait([self](const boost::system::error_code& error) {
      if (!error && !self->reported_) {
        self->signal_group(SIGKILL);
      }
    });
  });
}

}  // namespace hamr::server::supervisor
