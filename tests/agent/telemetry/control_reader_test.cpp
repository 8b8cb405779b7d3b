#include "agent/telemetry/control_reader.hpp"

#include <unistd.h>

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace hamr::agent::telemetry {
namespace {

using std::chrono::milliseconds;

struct Pipe {
  int fds[2] = {-1, -1};
  Pipe() { EXPECT_EQ(::pipe(fds), 0); }
  ~Pipe() {
    close_write();
    ::close(fds[0]);
  }
  void write(const std::string& text) const {
    ASSERT_EQ(::write(fds[1], text.data(), text.size()), static_cast<ssize_t>(text.size()));
  }
  void close_write() {
    if (fds[1] >= 0) {
      ::close(fds[1]);
      fds[1] = -1;
    }
  }
};

TEST(ControlReaderTest, SplitsLinesAcrossReadsAndKeepsThemInOrder) {
  Pipe pipe;
  ControlReader reader(pipe.fds[0]);
  pipe.write("{\"type\":\"shut");
  pipe.write("down\"}\n{\"type\":\"cancel_task\",\"id\":1}\n{\"partial\"");
  pipe.close_write();
  std::vector<std::string> lines;
  while (!reader.at_end() || reader.wait(milliseconds(0))) {
    reader.wait(milliseconds(5000));
    for (auto& line : reader.take_lines()) {
      lines.push_back(line);
    }
  }
  ASSERT_EQ(lines.size(), 3U);
  EXPECT_EQ(lines[0], R"({"type":"shutdown"})");
  EXPECT_EQ(lines[1], R"({"type":"cancel_task","id":1})");
  // What came before end of file without a newline is still a line.
  EXPECT_EQ(lines[2], R"({"partial")");
  EXPECT_TRUE(reader.take_lines().empty());
}

TEST(ControlReaderTest, TakeLinesNowHasEveryLineWrittenBeforeItWhateverTheThreadDid) {
  // The robot loop takes the lines just before a decision: a line the
  // manager wrote before the server sent the cycle must be there, not left
  // to the reader thread's timing (it applied in that cycle or the next).
  Pipe pipe;
  ControlReader reader(pipe.fds[0]);
  for (int i = 0; i < 200; ++i) {
    const std::string line = R"({"type":"cancel_task","id":)" + std::to_string(i % 100) + "}";
    pipe.write(line + "\n");
    const auto lines = reader.take_lines_now();
    ASSERT_EQ(lines, std::vector<std::string>{line}) << "line " << i;
  }
  // A line cut in two is taken once whole.
  pipe.write(R"({"type":"shut)");
  EXPECT_TRUE(reader.take_lines_now().empty());
  pipe.write("down\"}\n");
  EXPECT_EQ(reader.take_lines_now(), std::vector<std::string>{R"({"type":"shutdown"})"});
  pipe.close_write();
  EXPECT_TRUE(reader.take_lines_now().empty());
  EXPECT_TRUE(reader.at_end());
}

TEST(ControlReaderTest, StopsAtOnceWhenDestroyedWhileNothingArrives) {
  Pipe pipe;
  {
    ControlReader reader(pipe.fds[0]);
    EXPECT_FALSE(reader.wait(milliseconds(10)));
    EXPECT_FALSE(reader.at_end());
  }
  SUCCEED();
}

TEST(ControlReaderTest, CutsOverlongLines) {
  Pipe pipe;
  ControlReader reader(pipe.fds[0]);
  std::string huge(ControlReader::kMaxLine + 100, 'a');
  huge.push_back('\n');
  pipe.write(huge.substr(0, 32768));
  pipe.write(huge.substr(32768));
  ASSERT_TRUE(reader.wait(milliseconds(5000)));
  const auto lines = reader.take_lines();
  ASSERT_EQ(lines.size(), 1U);
  EXPECT_EQ(lines[0].size(), ControlReader::kMaxLine);
}

}  // namespace
}  // namespace hamr::agent::telemetry
