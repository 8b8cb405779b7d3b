#pragma once

#include <sys/types.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <deque>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/posix/stream_descriptor.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/strand.hpp>
#include <tl/expected.hpp>

namespace hamr::server::supervisor {

// What to run. `argv[0]` is the program (a path; PATH is not searched).
struct ProcessSpec {
  std::vector<std::string> argv;
  // Added to (or replacing in) the manager's environment.
  std::vector<std::pair<std::string, std::string>> env;
  // Working directory; empty keeps the manager's.
  std::filesystem::path cwd;
  // stderr is appended to this file (created 0644); empty sends it to
  // /dev/null (see stderr_to_stdout).
  std::filesystem::path stderr_log;
  // Also append every byte the process writes to stdout to `stderr_log`
  // (as read, overlong lines included), so the log holds both streams:
  // rcssserver reports on stdout. Ignored without a stderr_log.
  bool copy_stdout_to_log = false;
  // Send stderr into the stdout pipe instead of `stderr_log`, so its lines
  // reach the line handler too (and the log, with copy_stdout_to_log):
  // rcssserver writes its missed-cycle reports on stderr.
  bool stderr_to_stdout = false;
  // stdout is the stderr_log file itself (appended; /dev/null without one)
  // instead of a pipe: the line handler gets nothing, and nothing is left
  // to drain at the exit. For a command whose background children outlive
  // it (HELIOS base's start.sh): they inherit stdout, and a pipe the
  // manager stops reading after the command's exit kills each of them with
  // SIGPIPE at its next line. Not with stderr_to_stdout.
  bool stdout_to_log = false;
  // stdout lines longer than this are counted and skipped.
  std::size_t max_line = 64 * 1024;
  // Once the first stdout line has been read, read the pipe only every this
  // long instead of as bytes arrive: a process that writes a line at a time
  // (a robot writes a decision's lines every cycle, hundreds of times a
  // second) then costs a few wake-ups of the manager's I/O threads a second
  // instead of one a write. The bytes wait in the pipe, whose writer blocks
  // when it is full, and stay there when the writer dies, so nothing is
  // lost: lines arrive up to this much later. The first line comes at once
  // (it announces the process), the next after one to two periods, then at
  // every multiple of the period on the steady clock (the same instants for
  // every process, so their reads share a wake-up), and the rest at the
  // exit. Zero reads every line as it comes.
  std::chrono::milliseconds read_batching{0};
  // Run the process under Linux's SCHED_BATCH policy: when it is woken (a
  // datagram, a pipe) it does not preempt the task on the core but waits for
  // that task's slice. Meant for a synchronous match's robots: each is woken
  // by its own datagram while the simulator sends a cycle's hundred, and
  // without it they take the core from the simulator after each one. Their
  // timing does not change a synchronous game; a real-time match's would
  // (a wait of up to a slice, a few ms). If the kernel refuses the policy
  // the process runs as usual.
  bool batch_scheduling = false;
};

// How a process ended: exactly one of code (normal exit) and signal is set.
struct ExitStatus {
  std::optional<int> code;
  std::optional<int> signal;
};

// Why a process could not be started.
struct SpawnError {
  std::string message;
  int error_number = 0;
};

// One supervised child process: fork+exec in its own process group, killed
// with the manager (PR_SET_PDEATHSIG SIGKILL), every descriptor but its three
// standard ones closed. stdin is a pipe fed by queued asynchronous writes
// (a reader that went away costs an EPIPE, never a SIGPIPE); stdout is read
// line by line (and copied to the log when asked), unless it goes straight to
// the log (stdout_to_log); stderr goes to a log file. The exit is observed through a
// pidfd (no global SIGCHLD handler) and reported exactly once, after the
// stdout lines the process wrote (a short drain after the exit bounds the
// wait when a grandchild keeps stdout open).
//
// Ownership: created by spawn() as a shared_ptr; asynchronous operations
// keep it alive until the exit is reported. Destroying the last reference
// while the process runs kills its group (RAII: no orphans).
//
// Thread-safety: every handler, including the line and exit callbacks, runs
// on the strand passed to spawn(). The public methods may be called from any
// thread: they post their work to that strand.
class Process : public std::enable_shared_from_this<Process> {
 public:
  using Executor = boost::asio::strand<boost::asio::io_context::executor_type>;
  using LineHandler = std::function<void(std::string_view line)>;
  using ExitHandler = std::function<void(const ExitStatus& status)>;

  // Starts `spec`. `on_line` gets every stdout line (without the newline);
  // `on_exit` is called once when the process is gone. Fails when the pipes,
  // the log file, the fork or the exec fail (an exec failure is reported
  // here, not as an exit).
  [[nodiscard]] static tl::expected<std::shared_ptr<Process>, SpawnError> spawn(
      Executor executor, ProcessSpec spec, LineHandler on_line, ExitHandler on_exit);

  ~Process();
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  pid_t pid() const { return pid_; }
  // True until the exit was observed.
  bool running() const { return running_.load(); }

  // Queues `line` plus a newline for stdin. Ignored once stdin is closed or
  // the reader is gone.
  void write_line(std::string line);
  // Runs `then` on the executor once every line queued before this call is
  // in the pipe (the write returned) or dropped (stdin closed, the child
  // gone): a caller's next step may rely on the child being able to read
  // them.
  void after_writes(std::function<void()> then);
  // Closes stdin after the queued lines are written (end of file for the child).
  void close_stdin();
  // SIGKILL to the whole process group.
  void kill();
  // SIGTERM to the process group, then SIGKILL to it after `grace` unless it
  // exited first.
  void terminate(std::chrono::milliseconds grace);

  // stdout lines skipped because they exceeded ProcessSpec::max_line.
  std::size_t overlong_lines() const { return overlong_lines_.load(); }

  // Private: use spawn().
  struct Token {};
  // `stdout_copy_fd`: where stdout's bytes are copied (owned, closed by the
  // destructor), or -1.
  Process(Token, Executor executor, pid_t pid, int pidfd, int stdin_fd, int stdout_fd,
          int stdout_copy_fd, std::size_t max_line, std::chrono::milliseconds read_batching,
          LineHandler on_line, ExitHandler on_exit);

 private:
  void start();
  void do_read();
  void on_read(const boost::system::error_code& error, std::size_t bytes);
  // read_batching: the pipe, taken out of the reactor (whose edge-triggered
  // registration would wake an I/O thread at every write), is drained on a
  // timer.
  void start_batched_reads();
  // The next read at the first instant of the period's grid after `after`.
  void schedule_batched_read(std::chrono::steady_clock::time_point after);
  void read_batched();
  // stdout is at its end (or abandoned after the exit's drain): the last
  // unterminated line is delivered and the exit may be reported.
  void end_of_stdout();
  void do_wait_exit();
  void on_exit_ready(const boost::system::error_code& error);
  void do_write();
  void on_write(const boost::system::error_code& error);
  // `count` more lines left write_queue_: runs the after_writes() due.
  void lines_taken(std::size_t count);
  void take(std::string_view data);
  void copy_to_log(std::string_view data);
  void finish_if_done();
  void signal_group(int signal);

  Executor executor_;
  pid_t pid_;
  boost::asio::posix::stream_descriptor pidfd_;
  boost::asio::posix::stream_descriptor stdin_;
  boost::asio::posix::stream_descriptor stdout_;
  int stdout_copy_fd_;
  boost::asio::steady_timer kill_timer_;
  boost::asio::steady_timer drain_timer_;
  boost::asio::steady_timer batch_timer_;
  std::chrono::milliseconds read_batching_;
  // The stdout pipe once batched reads began (owned), else -1.
  int batched_fd_ = -1;
  bool line_seen_ = false;
  std::array<char, 16 * 1024> chunk_{};
  std::string line_;
  std::size_t max_line_;
  bool skipping_ = false;
  std::deque<std::string> write_queue_;
  bool writing_ = false;
  // after_writes() callers, each with how many queued lines it waits for.
  std::deque<std::pair<std::size_t, std::function<void()>>> after_writes_;
  // Lines taken off write_queue_ (written or dropped) so far, and queued.
  std::size_t lines_done_ = 0;
  std::size_t lines_queued_ = 0;
  bool stdin_closing_ = false;
  bool stdout_done_ = false;
  std::optional<ExitStatus> status_;
  bool reported_ = false;
  LineHandler on_line_;
  ExitHandler on_exit_;
  std::atomic<bool> running_{true};
  std::atomic<std::size_t> overlong_lines_{0};
};

}  // namespace hamr::server::supervisor
