#include "agent/telemetry/telemetry.hpp"

#include <algorithm>
#include <array>
#include <utility>

namespace hamr::agent::telemetry {

Telemetry::Telemetry(std::ostream& out, std::string team, std::size_t capacity,
                     std::chrono::milliseconds flush_interval)
    : out_(out),
      team_(std::move(team)),
      capacity_(capacity == 0 ? 1 : capacity),
      flush_policy_(flush_interval) {
  writer_ = std::thread([this] { run_writer(); });
}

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
    if (!writer_due()) {
      return true;
    }
  }
  wake_.notify_one();
  return true;
}

void Telemetry::flush() {
  {
    std::lock_guard lock(mutex_);
    flushed_by_caller_ = true;
    if (queued_ == 0) {
      return;
    }
    const auto now = FlushPolicy::Clock::now();
    if (!flush_policy_.due(now)) {
      // The writer is told once that it has lines to write when the
      // interval is up, not at every flush.
      if (flush_deferred_) {
        return;
      }
      flush_deferred_ = true;
    } else {
      flush_policy_.woke(now);
      flush_pending_ = true;
    }
  }
  wake_.notify_one();
}

bool Telemetry::writer_due() const {
  if (stopping_) {
    return true;
  }
  if (queued_ == 0) {
    return false;
  }
  return !flushed_by_caller_ || flush_pending_ ||
         queued_ >= std::max<std::size_t>(1, capacity_ / 2);
}

void Telemetry::run_writer() {
  // Swapped with the queue, so both keep their capacity: writing a batch
  // allocates nothing once they have grown.
  std::string batch;
  while (true) {
    std::size_t events = 0;
    {
      std::unique_lock lock(mutex_);
      while (!writer_due()) {
        if (!flush_deferred_) {
          wake_.wait(lock);
          continue;
        }
        // Events a flush left for later go out when the interval is up
        // even if no flush comes again: a robot that stops deciding (taken
        // off the pitch by a kill, held) flushes no more, and its last
        // cycle's lines must not wait for ever (docs/telemetry.md).
        if (wake_.wait_until(lock, flush_policy_.next_due()) == std::cv_status::timeout &&
            flush_deferred_ && !writer_due()) {
          flush_policy_.woke(FlushPolicy::Clock::now());
          break;
        }
      }
      flush_deferred_ = false;
      if (queued_ == 0 && stopping_) {
        return;
      }
      flush_pending_ = false;
      // Take the whole queue at once so emit() finds room again while we
      // write (which may block on a slow reader of the pipe).
      batch.swap(queue_);
      events = std::exchange(queued_, 0);
    }
    out_.write(batch.data(), static_cast<std::streamsize>(batch.size()));
    sent_.fetch_add(events);
    out_.flush();
    batch.clear();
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
  out_.write(line.data(), static_cast<std::streamsize>(line.size()));
  out_.flush();
}

TelemetryCounts Telemetry::counts() const {
  std::lock_guard lock(mutex_);
  return {sent_.load(), dropped_};
}

}  // namespace hamr::agent::telemetry
