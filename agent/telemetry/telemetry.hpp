#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <mutex>
#include <ostream>
#include <string>
#include <string_view>
#include <thread>

#include <nlohmann/json.hpp>

#include "agent/telemetry/event_fields.hpp"
#include "agent/telemetry/flush_policy.hpp"
#include "agent/telemetry/telemetry_sink.hpp"

namespace hamr::agent::telemetry {

// What the telemetry stream has done so far.
struct TelemetryCounts {
  // Events written to the stream (the final event not included).
  std::uint64_t sent = 0;
  // Events dropped because the buffer was full.
  std::uint64_t dropped = 0;
};

// The robot's telemetry stream: one JSON object per line, each stamped with
// "event", "cycle", "team" and "robot" (see docs/telemetry.md). emit() never
// waits for the stream: it renders the line and appends it to a bounded
// buffer. When the buffer is full the event is dropped and counted; the
// count goes out in the next `telemetry_overflow` event and in the final
// event. finish() drains the buffer and writes the final `telemetry_end`
// event {sent, dropped}, so a reader can check that it received exactly
// `sent` events before it.
//
// Who writes. Exactly one writer holds the stream at a time (`writing_`),
// so lines never interleave or reorder: either the caller of flush() or the
// writer thread.
//   - flush() (the robot loop, once a cycle, after its commands went out)
//     takes what is queued and, when the sink can write without waiting (a
//     pipe made non-blocking, a file: TelemetrySink::write_now), writes it
//     itself with one write; no thread is woken. What a full pipe did not
//     take, or everything for a sink that cannot write now, it hands to the
//     writer thread, which waits for the reader. When the writer thread
//     holds the stream, flush() only asks it to take the queue next. So once
//     flush() returns the cycle's lines are in the pipe or with the writer:
//     a robot killed with SIGKILL loses at most the cycle it died in.
//   - Until the first flush() every emit() wakes the writer thread; after
//     it, emit() wakes it only when the buffer is half full.
//   - Lines no flush takes (emitted on another thread, or while the robot
//     decides no more, e.g. taken off the pitch) are written by the writer
//     thread once they have waited `unflushed_delay`: it looks that often.
//   - `flush_interval` > 0 lets a flush take the queue only that long after
//     the last (FlushPolicy); the lines a flush within it left are written
//     by the writer thread when it is up, a flush coming or not. Saves
//     writes, and a SIGKILLed robot may lose that much of its last events.
//
// Owns the writer thread; the sink must outlive the object. emit(),
// set_robot() and counts() are thread-safe; flush() and finish() are called
// from the owning thread, finish() once (the destructor calls it if nobody
// did).
class Telemetry {
 public:
  static constexpr std::size_t kDefaultCapacity = 4096;
  static constexpr std::chrono::milliseconds kDefaultFlushInterval{0};
  static constexpr std::chrono::milliseconds kDefaultUnflushedDelay{100};

  // Writes to `sink` (e.g. FdSink on stdout).
  Telemetry(std::unique_ptr<TelemetrySink> sink, std::string team,
            std::size_t capacity = kDefaultCapacity,
            std::chrono::milliseconds flush_interval = kDefaultFlushInterval,
            std::chrono::milliseconds unflushed_delay = kDefaultUnflushedDelay);
  // Writes to `out` (a StreamSink: every write on the writer thread).
  Telemetry(std::ostream& out, std::string team, std::size_t capacity = kDefaultCapacity,
            std::chrono::milliseconds flush_interval = kDefaultFlushInterval,
            std::chrono::milliseconds unflushed_delay = kDefaultUnflushedDelay);
  Telemetry(const Telemetry&) = delete;
  Telemetry& operator=(const Telemetry&) = delete;
  ~Telemetry();

  // The uniform number stamped on later events (0 until the init reply).
  void set_robot(int unum) { robot_.store(unum); }

  // Queues event `name` of `cycle` with `fields` (an object; its own
  // "event", "cycle", "team" and "robot" keys are overwritten). Returns
  // false when the buffer was full and the event was dropped, or after
  // finish().
  bool emit(std::string_view name, int cycle, nlohmann::json fields = nlohmann::json::object());

  // The same without a JSON document: `fields` (keys other than the stamps,
  // distinct) are rendered straight into the line, byte for byte what
  // emit() writes for the same object. For the events of every cycle.
  bool emit_fields(std::string_view name, int cycle, std::initializer_list<Field> fields);

  // Writes everything queued, or hands it to the writer thread, if the
  // flush interval has passed since the last (see the class comment); from
  // now on emit() leaves the writing to flush(). Never waits for the
  // stream.
  void flush();

  // Writes everything queued, then `telemetry_end` {sent, dropped} for
  // `cycle` with the fields of `extra` (an object; e.g. the robot's blocked
  // message totals), flushes and stops the writer. Later emit() calls are
  // dropped (and not counted).
  void finish(int cycle, nlohmann::json extra = nlohmann::json::object());

  [[nodiscard]] TelemetryCounts counts() const;

 private:
  using Clock = FlushPolicy::Clock;

  void run_writer();
  // Whether the writer thread should take the queue at `now` (mutex_ held,
  // nobody writing).
  [[nodiscard]] bool writer_due(Clock::time_point now) const;
  // When the writer thread must look again at the latest (mutex_ held).
  [[nodiscard]] Clock::time_point writer_deadline(Clock::time_point now) const;
  // Queues one rendered line (with its newline) of `cycle`.
  bool enqueue(const std::string& line, int cycle);
  // The line of a JSON event, newline included.
  static void render(std::string& out, const nlohmann::json& event);

  std::unique_ptr<TelemetrySink> sink_;
  std::string team_;
  std::size_t capacity_;
  std::chrono::milliseconds unflushed_delay_;
  std::atomic<int> robot_{0};

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  // The queued lines, back to back, and how many there are.
  std::string queue_;
  std::size_t queued_ = 0;
  FlushPolicy flush_policy_;
  bool stopping_ = false;
  bool finished_ = false;
  // flush() was called once: emit() no longer wakes the writer itself.
  bool flushed_by_caller_ = false;
  // flush() or the writer thread holds the stream: the one writer.
  bool writing_ = false;
  // The writer thread should take the queue as soon as nobody writes
  // (before the first flush, a half-full buffer, a flush that found the
  // stream held or a sink that cannot write now).
  bool write_requested_ = false;
  // A flush() came within the interval with events queued: the writer
  // writes them when the interval is up (FlushPolicy::next_due), flushed
  // again or not.
  bool flush_deferred_ = false;
  // When the oldest queued line was queued (set once the caller flushes).
  Clock::time_point oldest_queued_{};
  // What a flush could not write, from `handed_offset_` on, with the count
  // of its events: the writer thread writes it next and holds the stream
  // (writing_) until then.
  std::string handed_;
  std::size_t handed_offset_ = 0;
  std::size_t handed_events_ = 0;
  // The batch flush() writes; kept to reuse its capacity.
  std::string flush_batch_;
  // Drops not yet reported in a telemetry_overflow event.
  std::uint64_t unreported_drops_ = 0;
  std::uint64_t dropped_ = 0;
  int last_cycle_ = 0;
  // Written by the writer thread only; read after it joined or through
  // counts() (atomic).
  std::atomic<std::uint64_t> sent_{0};
  std::thread writer_;
};

}  // namespace hamr::agent::telemetry
