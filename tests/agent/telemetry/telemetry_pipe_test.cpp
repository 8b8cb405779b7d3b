// Telemetry on real descriptors (FdSink): the robot's stdout is a pipe to
// the manager, so these tests write into pipes and read them back.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include "agent/telemetry/telemetry.hpp"
#include "agent/telemetry/telemetry_sink.hpp"

namespace hamr::agent::telemetry {
namespace {

using nlohmann::json;
using std::chrono::hours;
using std::chrono::milliseconds;

// A pipe whose two ends close with it.
struct OutputPipe {
  int read_end = -1;
  int write_end = -1;
  OutputPipe() {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) == 0) {
      read_end = fds[0];
      write_end = fds[1];
    }
  }
  OutputPipe(const OutputPipe&) = delete;
  OutputPipe& operator=(const OutputPipe&) = delete;
  ~OutputPipe() {
    close_write();
    if (read_end >= 0) {
      ::close(read_end);
    }
  }
  void close_write() {
    if (write_end >= 0) {
      ::close(write_end);
      write_end = -1;
    }
  }
  [[nodiscard]] int bytes_waiting() const {
    int n = -1;
    ::ioctl(read_end, FIONREAD, &n);
    return n;
  }
  // Reads exactly `n` bytes (a blocking read end; the 60 s are only a
  // failure guard against a writer that never writes).
  [[nodiscard]] std::optional<std::string> read_exactly(std::size_t n) const {
    std::string text;
    while (text.size() < n) {
      pollfd ready{read_end, POLLIN, 0};
      if (::poll(&ready, 1, 60'000) != 1) {
        return std::nullopt;
      }
      char buffer[4096];
      const ssize_t got = ::read(read_end, buffer, std::min(sizeof buffer, n - text.size()));
      if (got <= 0) {
        return std::nullopt;
      }
      text.append(buffer, static_cast<std::size_t>(got));
    }
    return text;
  }
  // Everything until the write end is closed.
  [[nodiscard]] std::string read_to_end() const {
    std::string text;
    char buffer[4096];
    for (ssize_t got; (got = ::read(read_end, buffer, sizeof buffer)) > 0;) {
      text.append(buffer, static_cast<std::size_t>(got));
    }
    return text;
  }
};

std::vector<json> parse_written_lines(const std::string& text) {
  std::vector<json> events;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    events.push_back(json::parse(line));
  }
  return events;
}

bool is_non_blocking(int fd) { return (::fcntl(fd, F_GETFL) & O_NONBLOCK) != 0; }

TEST(TelemetryPipeTest, FlushPutsTheCyclesLinesInThePipeBeforeItReturns) {
  OutputPipe pipe;
  ASSERT_GE(pipe.write_end, 0);
  std::string expected;
  {
    // No delay-driven write can get in first: only flush() writes here.
    Telemetry telemetry(std::make_unique<FdSink>(pipe.write_end), "HAMR",
                        Telemetry::kDefaultCapacity, Telemetry::kDefaultFlushInterval, hours(1));
    EXPECT_TRUE(is_non_blocking(pipe.write_end));
    telemetry.set_robot(4);
    telemetry.flush();
    for (int i = 0; i < 3; ++i) {
      EXPECT_TRUE(telemetry.emit_fields("say", 12, {{"text", "c4Bid375"}, {"n", i}}));
    }
    // Nothing goes out between flushes.
    EXPECT_EQ(pipe.bytes_waiting(), 0);
    telemetry.flush();
    // Written by flush() itself, on this thread: no writer thread to wait for.
    const int waiting = pipe.bytes_waiting();
    const auto written = pipe.read_exactly(static_cast<std::size_t>(waiting));
    ASSERT_TRUE(written.has_value());
    const auto events = parse_written_lines(*written);
    ASSERT_EQ(events.size(), 3U);
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(events[static_cast<std::size_t>(i)]["n"], i);
      EXPECT_EQ(events[static_cast<std::size_t>(i)]["robot"], 4);
    }
    telemetry.finish(13);
  }
  // The descriptor's flags are given back.
  EXPECT_FALSE(is_non_blocking(pipe.write_end));
  pipe.close_write();
  const auto end = parse_written_lines(pipe.read_to_end());
  ASSERT_EQ(end.size(), 1U);
  EXPECT_EQ(end[0]["event"], "telemetry_end");
  EXPECT_EQ(end[0]["sent"], 3);
}

TEST(TelemetryPipeTest, AFullPipeDropsCountsKeepsTheOrderAndFinishDrains) {
  OutputPipe pipe;
  ASSERT_GE(pipe.write_end, 0);
  // One page: a few cycles fill it while nobody reads.
  ASSERT_GT(::fcntl(pipe.write_end, F_SETPIPE_SZ, 4096), 0);
  const std::string text(150, 'x');
  std::uint64_t emitted = 0;
  std::thread reader;
  std::string received;
  {
    Telemetry telemetry(std::make_unique<FdSink>(pipe.write_end), "HAMR", 16,
                        Telemetry::kDefaultFlushInterval, hours(1));
    telemetry.flush();
    // Cycles of four events and a flush, until the pipe is full, the
    // writer thread holds the rest of a flush's batch (a partial write) and
    // waits for the reader, and the buffer overflows.
    for (int cycle = 0; telemetry.counts().dropped < 10; ++cycle) {
      ASSERT_LT(cycle, 10'000) << "the buffer never overflowed";
      for (int i = 0; i < 4; ++i) {
        telemetry.emit_fields("heard", cycle, {{"seq", emitted++}, {"text", text}});
      }
      telemetry.flush();
    }
    // Now the slow reader reads, and finish() drains everything queued.
    reader = std::thread([&] { received = pipe.read_to_end(); });
    telemetry.finish(99);
  }
  pipe.close_write();
  reader.join();

  const auto events = parse_written_lines(received);
  ASSERT_FALSE(events.empty());
  const json& end = events.back();
  ASSERT_EQ(end["event"], "telemetry_end");
  EXPECT_EQ(end["sent"].get<std::size_t>(), events.size() - 1);
  std::uint64_t delivered = 0;
  std::uint64_t reported_drops = 0;
  std::int64_t last_seq = -1;
  for (std::size_t i = 0; i + 1 < events.size(); ++i) {
    if (events[i]["event"] == "telemetry_overflow") {
      reported_drops += events[i]["dropped"].get<std::uint64_t>();
      continue;
    }
    // Nothing reordered, nothing torn (every line parsed).
    const auto seq = events[i]["seq"].get<std::int64_t>();
    EXPECT_GT(seq, last_seq);
    last_seq = seq;
    ++delivered;
  }
  EXPECT_EQ(delivered + end["dropped"].get<std::uint64_t>(), emitted);
  EXPECT_GE(end["dropped"].get<std::uint64_t>(), 10U);
  EXPECT_LE(reported_drops, end["dropped"].get<std::uint64_t>());
}

TEST(TelemetryPipeTest, LinesNoFlushTakesAreWrittenAfterTheDelay) {
  // A robot taken off the pitch decides, and flushes, no more; events of
  // other threads come between flushes. The writer thread writes them once
  // they waited the delay, without a flush.
  OutputPipe pipe;
  ASSERT_GE(pipe.write_end, 0);
  Telemetry telemetry(std::make_unique<FdSink>(pipe.write_end), "HAMR",
                      Telemetry::kDefaultCapacity, Telemetry::kDefaultFlushInterval,
                      milliseconds(5));
  telemetry.flush();
  std::thread other([&] { telemetry.emit_fields("replan", 40, {{"reason", "deadline"}}); });
  other.join();
  telemetry.emit_fields("heard", 41, {{"from", 7}});
  // Both lines come by themselves.
  std::string text;
  while (std::count(text.begin(), text.end(), '\n') < 2) {
    const auto more = pipe.read_exactly(1);
    ASSERT_TRUE(more.has_value()) << "lines without a flush never came";
    text += *more;
  }
  const auto events = parse_written_lines(text);
  ASSERT_EQ(events.size(), 2U);
  EXPECT_EQ(events[0]["event"], "replan");
  EXPECT_EQ(events[1]["event"], "heard");
  telemetry.finish(41);
}

TEST(TelemetryPipeTest, ARegularFileIsWrittenByFlushItself) {
  std::FILE* file = std::tmpfile();
  ASSERT_NE(file, nullptr);
  const int fd = ::fileno(file);
  {
    FdSink sink(fd);
    EXPECT_TRUE(sink.writes_now());
    EXPECT_FALSE(is_non_blocking(fd));
  }
  Telemetry telemetry(std::make_unique<FdSink>(fd), "HAMR", Telemetry::kDefaultCapacity,
                      Telemetry::kDefaultFlushInterval, hours(1));
  telemetry.flush();
  telemetry.emit_fields("say", 3, {{"text", "a"}});
  telemetry.flush();
  char buffer[256];
  const ssize_t n = ::pread(fd, buffer, sizeof buffer, 0);
  ASSERT_GT(n, 0);
  const auto events = parse_written_lines(std::string(buffer, static_cast<std::size_t>(n)));
  ASSERT_EQ(events.size(), 1U);
  EXPECT_EQ(events[0]["text"], "a");
  telemetry.finish(3);
  std::fclose(file);
}

TEST(TelemetryPipeTest, ATerminalIsNeverMadeNonBlocking) {
  const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
  if (master < 0 || ::grantpt(master) != 0 || ::unlockpt(master) != 0) {
    GTEST_SKIP() << "no pseudo-terminal here";
  }
  const int terminal = ::open(::ptsname(master), O_WRONLY | O_NOCTTY | O_CLOEXEC);
  ASSERT_GE(terminal, 0);
  {
    FdSink sink(terminal);
    EXPECT_FALSE(sink.writes_now());
    EXPECT_FALSE(is_non_blocking(terminal));
    EXPECT_EQ(sink.write_now("x\n"), std::nullopt);
  }
  ::close(terminal);
  ::close(master);
}

TEST(TelemetryPipeTest, APipeSharedWithAStandardDescriptorIsLeftBlocking) {
  // E.g. `hamr-agent 2>&1 | …`: the logger writes the same pipe and does
  // not expect EAGAIN. Here descriptor 0 stands in for it.
  OutputPipe pipe;
  ASSERT_GE(pipe.write_end, 0);
  const int saved_stdin = ::dup(0);
  ASSERT_GE(saved_stdin, 0);
  ASSERT_EQ(::dup2(pipe.write_end, 0), 0);
  {
    FdSink sink(pipe.write_end);
    EXPECT_FALSE(sink.writes_now());
    EXPECT_FALSE(is_non_blocking(pipe.write_end));
  }
  ::dup2(saved_stdin, 0);
  ::close(saved_stdin);
  // The writer thread writes it, all the same.
  {
    Telemetry telemetry(std::make_unique<FdSink>(pipe.write_end), "HAMR");
    telemetry.flush();
    telemetry.emit_fields("say", 1, {{"text", "b"}});
    telemetry.flush();
    telemetry.finish(1);
  }
  pipe.close_write();
  const auto events = parse_written_lines(pipe.read_to_end());
  ASSERT_EQ(events.size(), 2U);
  EXPECT_EQ(events[0]["text"], "b");
  EXPECT_EQ(events[1]["sent"], 1);
}

}  // namespace
}  // namespace hamr::agent::telemetry
