#include "agent/telemetry/telemetry.hpp"

#include <algorithm>
#include <array>
#include <utility>

namespace hamr::agent::telemetry {

Telemetry::Telemetry(std::unique_ptr<TelemetrySink> sink, std::string team, std::size_t capacity,
                     std::chrono::milliseconds flush_interval,
                     std::chrono::milliseconds unflushed_delay)
    : sink_(std::move(sink)),
      team_(std::move(team)),
      capacity_(capacity == 0 ? 1 : capacity),
      unflushed_delay_(unflushed_delay),
      flush_policy_(flush_interval) {
  writer_ = std::thread([this] { run_writer(); });
}

Telemetry::Telemetry(std::ostream& out, std::string team, std::size_t capacity,
                     std::chrono::milliseconds flush_interval,
                     std::chrono::milliseconds unflushed_delay)
    : Telemetry(std::make_unique<StreamSink>(out), std::move(team), capacity, flush_interval,
                unflushed_delay) {}

Telemetry::~Telemetry() {
  if (writer_.joinable()) {
    finish(last_cycle_);
  }
}

void Telemetry::render(std::string& out, const nlohmann::json& event) {
  // Invalid UTF-8 (a garbled heard text) is replaced, never thrown.
  out += event.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  out += '\n';
}

bool Telemetry::emit(std::string_view name, int cycle, nlohmann::json fields) {
  if (!fields.is_object()) {
    fields = nlohmann::json::object();
  }
  fields["event"] = name;
  fields["cycle"] = cycle;
  fields["team"] = team_;
  fields["robot"] = robot_.load();
  // Rendered here, not on the writer: the line is what the queue holds.
  thread_local std::string line;
  line.clear();
  render(line, fields);
  return enqueue(line, cycle);
}

bool Telemetry::emit_fields(std::string_view name, int cycle,
                            std::initializer_list<Field> fields) {
  const std::array<Field, 4> stamps{{{"event", name},
                                     {"cycle", cycle},
                                     {"team", team_},
                                     {"robot", robot_.load()}}};
  thread_local std::string line;
  line.clear();
  // The stamps come first, so they win over a caller's field of their name
  // as they do in emit().
  append_json_object(line, stamps, std::span<const Field>(fields.begin(), fields.size()));
  line += '\n';
  return enqueue(line, cycle);
}

bool Telemetry::enqueue(const std::string& line, int cycle) {
  {
    // Held only to append: the decision thread never waits for the stream.
    std::lock_guard lock(mutex_);
    if (stopping_) {
      return false;
    }
    last_cycle_ = cycle;
    if (queued_ >= capacity_) {
      ++dropped_;
      ++unreported_drops_;
      return false;
    }
    if (queued_ == 0) {
      // One clock read a cycle: the age the writer thread checks for lines
      // no flush takes.
      oldest_queued_ = Clock::now();
    }
    if (unreported_drops_ > 0 && queued_ + 1 < capacity_) {
      // Report the drops ahead of the event that found room again, so the
      // overflow is visible while the match runs, not only at the end.
      render(queue_, nlohmann::json{{"event", "telemetry_overflow"},
                                    {"cycle", cycle},
                                    {"team", team_},
                                    {"robot", robot_.load()},
                                    {"dropped", unreported_drops_},
                                    {"dropped_total", dropped_}});
      ++queued_;
      unreported_drops_ = 0;
    }
    queue_ += line;
    ++queued_;
    if (flushed_by_caller_ && queued_ < std::max<std::size_t>(1, capacity_ / 2)) {
      return true;
    }
    write_requested_ = true;
    if (writing_) {
      // The holder of the stream passes the request on when it is done.
      return true;
    }
  }
  wake_.notify_one();
  return true;
}

void Telemetry::flush() {
  std::size_t events = 0;
  {
    std::unique_lock lock(mutex_);
    const bool first = !flushed_by_caller_;
    flushed_by_caller_ = true;
    if (queued_ == 0) {
      if (first) {
        // The writer waited for emit() to wake it; from now on it looks by
        // the clock for lines no flush takes.
        lock.unlock();
        wake_.notify_one();
      }
      return;
    }
    const auto now = Clock::now();
    if (!flush_policy_.due(now)) {
      // The writer is told once that it has lines to write when the
      // interval is up, not at every flush.
      if (flush_deferred_) {
        return;
      }
      flush_deferred_ = true;
      if (writing_) {
        return;
      }
    } else if (writing_) {
      // The writer thread holds the stream (a slow reader): it takes the
      // queue after what it is writing. Never wait for it here.
      flush_policy_.woke(now);
      write_requested_ = true;
      return;
    } else {
      flush_policy_.woke(now);
      flush_deferred_ = false;
      writing_ = true;
      // Everything queued is ours to write: no request is left over.
      write_requested_ = false;
      flush_batch_.swap(queue_);
      events = std::exchange(queued_, 0);
    }
  }
  if (events == 0) {
    // Deferred: the writer arms its timer for the interval's end.
    wake_.notify_one();
    return;
  }
  // We hold the stream; emit() appends to the queue meanwhile.
  const std::optional<std::size_t> written = sink_->write_now(flush_batch_);
  bool wake = false;
  {
    std::lock_guard lock(mutex_);
    if (written && *written == flush_batch_.size()) {
      sent_.fetch_add(events);
      flush_batch_.clear();
      writing_ = false;
      // An emit() that wanted the writer while we wrote (a half-full buffer).
      wake = write_requested_ && queued_ > 0;
    } else {
      // A full pipe took part or nothing, or the sink cannot write now: the
      // writer thread finishes this batch first and holds the stream
      // (writing_ stays set) until then, so nothing overtakes it.
      handed_.swap(flush_batch_);
      handed_offset_ = written.value_or(0);
      handed_events_ = events;
      wake = true;
    }
  }
  if (wake) {
    wake_.notify_one();
  }
}

bool Telemetry::writer_due(Clock::time_point now) const {
  if (queued_ == 0) {
    return false;
  }
  if (stopping_ || write_requested_) {
    return true;
  }
  if (flush_deferred_) {
    return now >= flush_policy_.next_due();
  }
  return flushed_by_caller_ && now - oldest_queued_ >= unflushed_delay_;
}

Telemetry::Clock::time_point Telemetry::writer_deadline(Clock::time_point now) const {
  if (!flushed_by_caller_) {
    // Every emit() wakes the writer until the first flush.
    return Clock::time_point::max();
  }
  if (writing_ || queued_ == 0) {
    // flush() is writing (it wakes us if it hands over or has a request),
    // or nothing is queued: emit() does not wake us for lines no flush
    // takes, so look again a delay from now.
    return now + unflushed_delay_;
  }
  if (flush_deferred_) {
    return flush_policy_.next_due();
  }
  return oldest_queued_ + unflushed_delay_;
}

void Telemetry::run_writer() {
  // Swapped with the queue or the handed batch, so both keep their
  // capacity: writing a batch allocates nothing once they have grown.
  std::string batch;
  std::unique_lock lock(mutex_);
  while (true) {
    std::size_t offset = 0;
    std::size_t events = 0;
    const auto now = Clock::now();
    if (!handed_.empty()) {
      // A flush handed us the stream with the rest of its batch.
      batch.swap(handed_);
      offset = std::exchange(handed_offset_, 0);
      events = std::exchange(handed_events_, 0);
    } else if (!writing_ && writer_due(now)) {
      if (flush_deferred_) {
        // Lines a flush left within the interval: this write is the
        // interval's.
        flush_policy_.woke(now);
      }
      flush_deferred_ = false;
      write_requested_ = false;
      writing_ = true;
      // Take the whole queue at once so emit() finds room again while we
      // write (which may block on a slow reader of the pipe).
      batch.swap(queue_);
      events = std::exchange(queued_, 0);
    } else if (!writing_ && stopping_) {
      // Stopping and nothing queued (writer_due is true for any line).
      return;
    } else {
      const auto deadline = writer_deadline(now);
      if (deadline == Clock::time_point::max()) {
        wake_.wait(lock);
      } else {
        wake_.wait_until(lock, deadline);
      }
      continue;
    }
    lock.unlock();
    sink_->write_all(std::string_view(batch).substr(offset));
    sent_.fetch_add(events);
    batch.clear();
    lock.lock();
    writing_ = false;
  }
}

void Telemetry::finish(int cycle, nlohmann::json extra) {
  {
    std::lock_guard lock(mutex_);
    if (finished_) {
      return;
    }
    finished_ = true;
    stopping_ = true;
  }
  wake_.notify_one();
  if (writer_.joinable()) {
    writer_.join();
  }
  const TelemetryCounts counts = this->counts();
  nlohmann::json end = extra.is_object() ? std::move(extra) : nlohmann::json::object();
  end["event"] = "telemetry_end";
  end["cycle"] = cycle;
  end["team"] = team_;
  end["robot"] = robot_.load();
  end["sent"] = counts.sent;
  end["dropped"] = counts.dropped;
  std::string line;
  render(line, end);
  sink_->write_all(line);
}

TelemetryCounts Telemetry::counts() const {
  std::lock_guard lock(mutex_);
  return {sent_.load(), dropped_};
}

}  // namespace hamr::agent::telemetry
