#include "server/supervisor/process.hpp"

#include <fcntl.h>
#include <sched.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/strand.hpp>
#include <gtest/gtest.h>

#include "tests/support/wait.hpp"

namespace hamr::server::supervisor {
namespace {

namespace asio = boost::asio;
using namespace std::chrono_literals;
using test_support::gone_within;
using test_support::run_until;

ProcessSpec spec_of(std::vector<std::string> argv) {
  ProcessSpec spec;
  spec.argv = std::move(argv);
  return spec;
}

ProcessSpec sh_spec(const std::string& script) { return spec_of({"/bin/sh", "-c", script}); }

// One spawned child and what it reported.
struct Child {
  asio::io_context io;
  asio::strand<asio::io_context::executor_type> strand{asio::make_strand(io)};
  std::vector<std::string> lines;
  std::optional<ExitStatus> exit;
  int exits = 0;
  std::shared_ptr<Process> process;

  void spawn(ProcessSpec spec) {
    auto result = Process::spawn(
        strand, std::move(spec), [this](std::string_view line) { lines.emplace_back(line); },
        [this](const ExitStatus& status) {
          exit = status;
          ++exits;
        });
    ASSERT_TRUE(result) << result.error().message;
    process = *result;
  }
  void sh(const std::string& script) { spawn(sh_spec(script)); }
  bool wait_exit() {
    return run_until(io, [this] { return exit.has_value(); });
  }
  bool wait_lines(std::size_t n) {
    return run_until(io, [this, n] { return lines.size() >= n || exit.has_value(); }) &&
           lines.size() >= n;
  }
};

TEST(ProcessTest, ReportsLinesThenExitCode) {
  Child run;
  run.sh("echo one; echo two; printf three; exit 3");
  ASSERT_TRUE(run.wait_exit());
  EXPECT_EQ(run.lines, (std::vector<std::string>{"one", "two", "three"}));
  ASSERT_TRUE(run.exit->code);
  EXPECT_EQ(*run.exit->code, 3);
  EXPECT_FALSE(run.exit->signal);
  EXPECT_FALSE(run.process->running());
  run.io.restart();
  run.io.poll();
  EXPECT_EQ(run.exits, 1);
}

TEST(ProcessTest, ReportsTheKillingSignal) {
  Child run;
  run.sh("kill -TERM $$");
  ASSERT_TRUE(run.wait_exit());
  EXPECT_FALSE(run.exit->code);
  ASSERT_TRUE(run.exit->signal);
  EXPECT_EQ(*run.exit->signal, SIGTERM);
}

TEST(ProcessTest, StdinLinesArriveInOrder) {
  Child run;
  run.sh("read a; read b; echo \"$b $a\"; read c || echo eof");
  run.process->write_line("first");
  run.process->write_line("second");
  run.process->close_stdin();
  ASSERT_TRUE(run.wait_exit());
  EXPECT_EQ(run.lines, (std::vector<std::string>{"second first", "eof"}));
  EXPECT_EQ(run.exit->code, 0);
}

TEST(ProcessTest, AfterWritesWaitsUntilTheQueuedLinesAreInThePipe) {
  // What a held match's release waits for (MatchRunner): the robots' control
  // lines written, not just queued. 100 KiB do not fit a pipe (64 KiB)
  // while the child reads nothing; it reads them all on SIGUSR1.
  Child run;
  run.sh("trap 'wc -l; exit 0' USR1; echo ready; while :; do sleep 0.05; done");
  ASSERT_TRUE(run.wait_lines(1));
  for (int i = 0; i < 100; ++i) {
    run.process->write_line(std::string(1023, 'x'));
  }
  int written = 0;
  run.process->after_writes([&] { ++written; });
  // Cannot become true while the child does not read (the wait only bounds
  // the look).
  EXPECT_FALSE(run_until(run.io, [&] { return written > 0; }, 300ms));
  ::kill(run.process->pid(), SIGUSR1);
  ASSERT_TRUE(run_until(run.io, [&] { return written > 0; }));
  EXPECT_EQ(written, 1);
  // Nothing queued: at once.
  run.process->after_writes([&] { ++written; });
  ASSERT_TRUE(run_until(run.io, [&] { return written == 2; }));
  run.process->close_stdin();
  ASSERT_TRUE(run.wait_exit());
  EXPECT_EQ(run.lines.back(), "100");
  // The child gone, lines are dropped and the caller is not kept waiting.
  run.process->write_line("nobody reads this");
  run.process->after_writes([&] { ++written; });
  ASSERT_TRUE(run_until(run.io, [&] { return written == 3; }));
}

TEST(ProcessTest, WritingToAClosedStdinIsNoCrash) {
  Child run;
  run.sh("exec 0<&-; echo closed; exec sleep 100");
  ASSERT_TRUE(run.wait_lines(1));
  for (int i = 0; i < 100; ++i) {
    run.process->write_line("nobody reads this");
  }
  run.process->kill();
  ASSERT_TRUE(run.wait_exit());
  EXPECT_EQ(run.exit->signal, SIGKILL);
}

TEST(ProcessTest, KillTakesTheWholeProcessGroup) {
  Child run;
  run.sh("sleep 100 & echo $!; wait");
  ASSERT_TRUE(run.wait_lines(1));
  const pid_t grandchild = std::stoi(run.lines[0]);
  run.process->kill();
  ASSERT_TRUE(run.wait_exit());
  EXPECT_EQ(run.exit->signal, SIGKILL);
  EXPECT_TRUE(gone_within(grandchild, 5s));
}

TEST(ProcessTest, TerminateEscalatesToKillAfterTheGrace) {
  Child run;
  run.sh("trap '' TERM; echo ready; while :; do :; done");
  ASSERT_TRUE(run.wait_lines(1));
  run.process->terminate(100ms);
  ASSERT_TRUE(run.wait_exit());
  EXPECT_EQ(run.exit->signal, SIGKILL);
}

TEST(ProcessTest, TerminateLetsAWillingChildExit) {
  Child run;
  run.sh("trap 'echo bye; exit 0' TERM; echo ready; while :; do :; done");
  ASSERT_TRUE(run.wait_lines(1));
  run.process->terminate(10s);
  ASSERT_TRUE(run.wait_exit());
  EXPECT_EQ(run.exit->code, 0);
  EXPECT_EQ(run.lines.back(), "bye");
}

TEST(ProcessTest, OverlongLinesAreCountedAndSkipped) {
  Child run;
  ProcessSpec spec = sh_spec("echo short; printf '%050d\\n' 0; echo after");
  spec.max_line = 10;
  run.spawn(std::move(spec));
  ASSERT_TRUE(run.wait_exit());
  EXPECT_EQ(run.lines, (std::vector<std::string>{"short", "after"}));
  EXPECT_EQ(run.process->overlong_lines(), 1U);
}

TEST(ProcessTest, StderrIsAppendedToTheLog) {
  const auto log = std::filesystem::temp_directory_path() /
                   ("hamr-process-test-" + std::to_string(::getpid()) + ".log");
  std::filesystem::remove(log);
  for (const char* word : {"first", "second"}) {
    Child run;
    ProcessSpec spec = sh_spec(std::string("echo ") + word + " >&2; echo out");
    spec.stderr_log = log;
    run.spawn(std::move(spec));
    ASSERT_TRUE(run.wait_exit());
    EXPECT_EQ(run.lines, (std::vector<std::string>{"out"}));
  }
  std::ifstream in(log);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "first\nsecond\n");
  std::filesystem::remove(log);
}

TEST(ProcessTest, StdoutIsCopiedToTheLogWhenAsked) {
  // rcssserver reports on stdout: its log must hold both streams, while the
  // lines still reach the handler, an overlong one included in the log.
  const auto log = std::filesystem::temp_directory_path() /
                   ("hamr-process-copy-test-" + std::to_string(::getpid()) + ".log");
  std::filesystem::remove(log);
  Child run;
  ProcessSpec spec = sh_spec("echo out; echo err >&2; printf '%020d\\n' 0; printf tail");
  spec.stderr_log = log;
  spec.copy_stdout_to_log = true;
  spec.max_line = 10;
  run.spawn(std::move(spec));
  ASSERT_TRUE(run.wait_exit());
  EXPECT_EQ(run.lines, (std::vector<std::string>{"out", "tail"}));
  std::ifstream in(log);
  const std::string text(std::istreambuf_iterator<char>(in), {});
  for (const char* expected : {"out\n", "err\n", "00000000000000000000\n", "tail"}) {
    EXPECT_NE(text.find(expected), std::string::npos) << expected << " in " << text;
  }
  EXPECT_EQ(text.size(), std::string("out\nerr\n00000000000000000000\ntail").size());
  std::filesystem::remove(log);
}

TEST(ProcessTest, BackgroundChildrenKeepWritingToTheLogAfterTheCommandExited) {
  // Issue 12: HELIOS base's start.sh starts its players in the background
  // and exits, and they print on stdout for the whole match. Through a pipe
  // (copy_stdout_to_log) the manager stopped reading at the command's exit,
  // and each player died of SIGPIPE at its next line; with stdout_to_log
  // their stdout is the log file.
  const auto dir = std::filesystem::temp_directory_path() /
                   ("hamr-process-orphans-test-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto go = dir / "go";
  ASSERT_EQ(::mkfifo(go.c_str(), 0600), 0);
  Child run;
  ProcessSpec spec = sh_spec("(read line < '" + go.string() + "'; echo late; echo lived > '" +
                             (dir / "mark").string() + "') & echo early");
  spec.stderr_log = dir / "team.log";
  spec.stdout_to_log = true;
  run.spawn(std::move(spec));
  ASSERT_TRUE(run.wait_exit());
  EXPECT_EQ(run.exit->code, 0);
  EXPECT_TRUE(run.lines.empty());
  // The command is gone and its exit reported: now the child writes.
  std::ofstream(go) << "now\n";
  ASSERT_TRUE(run_until(run.io, [&] {
    std::ifstream mark(dir / "mark");
    return std::string(std::istreambuf_iterator<char>(mark), {}) == "lived\n";
  })) << "the background child died before it wrote its mark";
  std::ifstream in(dir / "team.log");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "early\nlate\n");
  std::filesystem::remove_all(dir);
}

TEST(ProcessTest, StdoutToLogRefusesStderrToStdout) {
  Child run;
  ProcessSpec spec = sh_spec("true");
  spec.stderr_log = std::filesystem::temp_directory_path() / "hamr-process-unused.log";
  spec.stdout_to_log = true;
  spec.stderr_to_stdout = true;
  const auto result = Process::spawn(run.strand, std::move(spec), nullptr, nullptr);
  ASSERT_FALSE(result);
  EXPECT_EQ(result.error().error_number, EINVAL);
}

TEST(ProcessTest, StderrJoinsStdoutWhenAsked) {
  // rcssserver writes its missed-cycle reports on stderr: the handler gets
  // them as lines, and the log holds them once.
  const auto log = std::filesystem::temp_directory_path() /
                   ("hamr-process-stderr-test-" + std::to_string(::getpid()) + ".log");
  std::filesystem::remove(log);
  Child run;
  ProcessSpec spec = sh_spec("echo out; echo err >&2; echo end");
  spec.stderr_log = log;
  spec.copy_stdout_to_log = true;
  spec.stderr_to_stdout = true;
  run.spawn(std::move(spec));
  ASSERT_TRUE(run.wait_exit());
  EXPECT_EQ(run.lines, (std::vector<std::string>{"out", "err", "end"}));
  std::ifstream in(log);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "out\nerr\nend\n");
  std::filesystem::remove(log);
}

TEST(ProcessTest, EnvironmentAndWorkingDirectoryApply) {
  Child run;
  ProcessSpec spec = sh_spec("echo \"$HAMR_PROCESS_TEST\"; pwd");
  spec.env = {{"HAMR_PROCESS_TEST", "forty-two"}};
  spec.cwd = "/";
  run.spawn(std::move(spec));
  ASSERT_TRUE(run.wait_exit());
  EXPECT_EQ(run.lines, (std::vector<std::string>{"forty-two", "/"}));
}

TEST(ProcessTest, OnlyTheStandardDescriptorsAreInherited) {
  // A descriptor someone opened without O_CLOEXEC must not leak either.
  const int leaky = ::open("/dev/null", O_RDONLY);
  ASSERT_GE(leaky, 0);
  Child run;
  run.sh("ls /proc/self/fd | wc -l");
  ::close(leaky);
  ASSERT_TRUE(run.wait_exit());
  ASSERT_EQ(run.lines.size(), 1U);
  // 0, 1, 2 and the descriptor ls opens to list the directory.
  EXPECT_EQ(std::stoi(run.lines[0]), 4);
}

// The scheduling policy of the process reading its own stat (field 41):
// SCHED_BATCH (3) when asked for, else the manager's own (SCHED_OTHER, 0).
TEST(ProcessTest, BatchSchedulingAppliesToTheProcessAndWhatItStarts) {
  for (const bool batch : {true, false}) {
    Child run;
    ProcessSpec spec = sh_spec("cut -d' ' -f41 /proc/self/stat");
    spec.batch_scheduling = batch;
    run.spawn(std::move(spec));
    ASSERT_TRUE(run.wait_exit());
    ASSERT_EQ(run.lines.size(), 1U);
    EXPECT_EQ(std::stoi(run.lines[0]), batch ? SCHED_BATCH : SCHED_OTHER) << batch;
  }
}

TEST(ProcessTest, ExecFailureIsAnError) {
  asio::io_context io;
  auto result = Process::spawn(asio::make_strand(io), spec_of({"/nonexistent/program"}),
                               nullptr, nullptr);
  ASSERT_FALSE(result);
  EXPECT_EQ(result.error().error_number, ENOENT);
}

TEST(ProcessTest, TheChildDiesWithItsSupervisor) {
  int pids[2];
  ASSERT_EQ(::pipe(pids), 0);
  const pid_t supervisor = ::fork();
  ASSERT_GE(supervisor, 0);
  if (supervisor == 0) {
    // The intermediate: spawns a long sleeper, tells its pid, dies.
    asio::io_context io;
    auto child = Process::spawn(asio::make_strand(io), spec_of({"/bin/sleep", "100"}),
                                nullptr, nullptr);
    const pid_t pid = child ? (*child)->pid() : -1;
    [[maybe_unused]] const auto n = ::write(pids[1], &pid, sizeof pid);
    ::_exit(0);
  }
  ::close(pids[1]);
  pid_t sleeper = -1;
  ASSERT_EQ(::read(pids[0], &sleeper, sizeof sleeper), static_cast<ssize_t>(sizeof sleeper));
  ::close(pids[0]);
  int status = 0;
  ASSERT_EQ(::waitpid(supervisor, &status, 0), supervisor);
  ASSERT_GT(sleeper, 0);
  const bool gone = gone_within(sleeper, 5s);
  if (!gone) {
    ::kill(sleeper, SIGKILL);
  }
  EXPECT_TRUE(gone);
}

TEST(ProcessTest, BatchedReadsDeliverEveryLineOfAWriterKilledMidStream) {
  Child run;
  ProcessSpec spec = sh_spec(
      "echo line-0; read go; i=1; while [ $i -lt 300 ]; do echo line-$i; i=$((i+1)); done; "
      "kill -KILL $$");
  spec.read_batching = 50ms;
  run.spawn(std::move(spec));
  // The rest is written once batched reads began.
  ASSERT_TRUE(run.wait_lines(1));
  run.process->write_line("go");
  ASSERT_TRUE(run.wait_exit());
  ASSERT_EQ(run.lines.size(), 300u);
  EXPECT_EQ(run.lines.front(), "line-0");
  EXPECT_EQ(run.lines.back(), "line-299");
  ASSERT_TRUE(run.exit->signal);
  EXPECT_EQ(*run.exit->signal, SIGKILL);
}

TEST(ProcessTest, BatchedReadsPauseAfterTheFirstLine) {
  Child run;
  ProcessSpec spec = sh_spec("echo first; read go; echo second; read done");
  spec.read_batching = 1s;
  run.spawn(std::move(spec));
  // The first line comes as it is written: it announces the process.
  ASSERT_TRUE(run.wait_lines(1));
  run.process->write_line("go");
  // The second is written at once but read only after the pause that
  // began with the read of the first.
  EXPECT_FALSE(run_until(run.io, [&] { return run.lines.size() >= 2; }, 300ms));
  ASSERT_TRUE(run.wait_lines(2));
  EXPECT_EQ(run.lines[1], "second");
  run.process->close_stdin();
  ASSERT_TRUE(run.wait_exit());
}

TEST(ProcessTest, TheExitEndsABatchingPause) {
  Child run;
  ProcessSpec spec = sh_spec("echo first; read go; echo second; exit 4");
  // Longer than run_until's guard: only the exit can end this pause in time.
  spec.read_batching = 60s;
  run.spawn(std::move(spec));
  ASSERT_TRUE(run.wait_lines(1));
  run.process->write_line("go");
  ASSERT_TRUE(run.wait_exit());
  EXPECT_EQ(run.lines, (std::vector<std::string>{"first", "second"}));
  ASSERT_TRUE(run.exit->code);
  EXPECT_EQ(*run.exit->code, 4);
}

}  // namespace
}  // namespace hamr::server::supervisor
