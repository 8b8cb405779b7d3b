#pragma once

#include <cstddef>
#include <optional>
#include <ostream>
#include <string_view>

namespace hamr::agent::telemetry {

// Where Telemetry's lines go. Telemetry calls a sink from one thread at a
// time (it hands the stream from one writer to the next under its mutex),
// so a sink needs no locking of its own.
class TelemetrySink {
 public:
  virtual ~TelemetrySink() = default;

  // Writes what it can of `bytes` at once, without waiting for a slow
  // reader: the number of bytes written (0 when the stream has no room
  // now), or nullopt when this sink cannot write without possibly waiting
  // (then nothing was written and the writer thread must do it). Called on
  // the robot's decision thread.
  virtual std::optional<std::size_t> write_now(std::string_view bytes) = 0;

  // Writes all of `bytes`, waiting for the stream as long as it takes.
  // Called on the writer thread, and by Telemetry::finish.
  virtual void write_all(std::string_view bytes) = 0;
};

// A std::ostream (tests, string streams): every write may wait, so all of
// them go through the writer thread; each write_all ends with a flush.
class StreamSink final : public TelemetrySink {
 public:
  explicit StreamSink(std::ostream& out) : out_(out) {}
  std::optional<std::size_t> write_now(std::string_view /*bytes*/) override { return std::nullopt; }
  void write_all(std::string_view bytes) override;

 private:
  std::ostream& out_;
};

// A file descriptor (the robot's stdout), not owned. What it is decides
// whether write_now() writes on the calling thread:
//   - a pipe (the manager's): yes, with one write(2) after setting
//     O_NONBLOCK on it — unless another of descriptors 0-2 is the same pipe
//     (e.g. `2>&1`), whose writers (the logger) do not expect EAGAIN; the
//     flags are restored on destruction. O_NONBLOCK belongs to the open
//     pipe, so other processes writing the same pipe see it too.
//   - a regular file or /dev/null: yes, a plain write (it does not wait for
//     a reader).
//   - anything else (a terminal, a socket, another device): no; never made
//     non-blocking, the writer thread writes.
// A write that fails (the reader closed the pipe and SIGPIPE is ignored)
// drops the rest of the stream silently, as a failed std::ostream does.
class FdSink final : public TelemetrySink {
 public:
  explicit FdSink(int fd);
  FdSink(const FdSink&) = delete;
  FdSink& operator=(const FdSink&) = delete;
  ~FdSink() override;

  std::optional<std::size_t> write_now(std::string_view bytes) override;
  void write_all(std::string_view bytes) override;

  // Whether write_now() writes (see the class comment).
  [[nodiscard]] bool writes_now() const { return writes_now_; }

 private:
  int fd_;
  bool writes_now_ = false;
  // The descriptor's flags before we set O_NONBLOCK, to restore.
  std::optional<int> saved_flags_;
  bool failed_ = false;
};

}  // namespace hamr::agent::telemetry
