#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>
#include <ostream>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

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
// waits for the stream: it appends to a bounded buffer and returns; a writer
// thread drains the buffer, serialises and writes. When the buffer is full
// the event is dropped and counted; the count goes out in the next
// `telemetry_overflow` event and in the final event. finish() drains the
// buffer and writes the final `telemetry_end` event {sent, dropped}, so a
// reader can check that it received exactly `sent` events before it.
//
// Until the first flush() every emit() wakes the writer. A caller that
// calls flush() (the robot loop, once a cycle) has its events written in
// one go per flush instead, so the writer wakes once a cycle rather than
// once an event; a half-full buffer wakes it anyway.
//
// Owns the writer thread; the stream must outlive the object. emit(),
// set_robot() and counts() are thread-safe; finish() is called once, from
// the owning thread (the destructor calls it if nobody did).
class Telemetry {
 public:
  static constexpr std::size_t kDefaultCapacity = 4096;

  Telemetry(std::ostream& out, std::string team, std::size_t capacity = kDefaultCapacity);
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

  // Wakes the writer for everything queued; from now on emit() leaves the
  // waking to flush() (see the class comment). Never waits for the stream.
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
  void write_line(const nlohmann::json& event);

  std::ostream& out_;
  std::string team_;
  std::size_t capacity_;
  std::atomic<int> robot_{0};

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<nlohmann::json> queue_;
  bool stopping_ = false;
  bool finished_ = false;
  // flush() was called once: emit() no longer wakes the writer itself.
  bool flushed_by_caller_ = false;
  // A flush() the writer has not served yet.
  bool flush_pending_ = false;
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
