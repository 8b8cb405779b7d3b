#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <mutex>
#include <ostream>
#include <string>
#include <string_view>
#include <thread>

#include <nlohmann/json.hpp>

#include "agent/telemetry/event_fields.hpp"
#include "agent/telemetry/flush_policy.hpp"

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
// buffer; a writer thread drains the buffer and writes. When the buffer is
// full the event is dropped and counted; the count goes out in the next
// `telemetry_overflow` event and in the final event. finish() drains the
// buffer and writes the final `telemetry_end` event {sent, dropped}, so a
// reader can check that it received exactly `sent` events before it.
//
// Until the first flush() every emit() wakes the writer. A caller that
// calls flush() (the robot loop, once a cycle) has its events written in
// one go per flush instead, and only when `flush_interval` has passed since
// the last wake (FlushPolicy); a half-full buffer wakes it anyway. The
// default interval, 0, wakes it at every flush: a robot killed with SIGKILL
// (a kill fault) then loses at most the cycle it died in. A longer interval
// saves the wake-ups of synchronous pace; the events a flush within it left
// are written when it is up even if no flush follows (a robot taken off the
// pitch decides no more), so none waits longer than the interval.
//
// Owns the writer thread; the stream must outlive the object. emit(),
// set_robot() and counts() are thread-safe; finish() is called once, from
// the owning thread (the destructor calls it if nobody did).
class Telemetry {
 public:
  static constexpr std::size_t kDefaultCapacity = 4096;
  static constexpr std::chrono::milliseconds kDefaultFlushInterval{0};

  Telemetry(std::ostream& out, std::string team, std::size_t capacity = kDefaultCapacity,
            std::chrono::milliseconds flush_interval = kDefaultFlushInterval);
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

  // Wakes the writer for everything queued if the flush interval has passed
  // since the last wake; from now on emit() leaves the waking to flush()
  // (see the class comment). Never waits for the stream.
  void flush();

  // Writes everything queued, then `telemetry_end` {sent, dropped} for
  // `cycle` with the fields of `extra` (an object; e.g. the robot's blocked
  // message totals), flushes and stops the writer. Later emit() calls are
  // dropped (and not counted).
  void finish(int cycle, nlohmann::json extra = nlohmann::json::object());

  [[nodiscard]] TelemetryCounts counts() const;

 private:
  void run_writer();
  // Whether the writer should take the queue now (mutex_ held).
  [[nodiscard]] bool writer_due() const;
  // Queues one rendered line (with its newline) of `cycle`.
  bool enqueue(const std::string& line, int cycle);
  // The line of a JSON event, newline included.
  static void render(std::string& out, const nlohmann::json& event);

  std::ostream& out_;
  std::string team_;
  std::size_t capacity_;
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
  // A flush() the writer has not served yet.
  bool flush_pending_ = false;
  // A flush() came within the interval with events queued: the writer
  // writes them when the interval is up (FlushPolicy::next_due), flushed
  // again or not.
  bool flush_deferred_ = false;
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
