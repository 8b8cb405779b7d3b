#include "agent/telemetry/telemetry.hpp"

#include <algorithm>
#include <utility>

namespace hamr::agent::telemetry {

Telemetry::Telemetry(std::ostream& out, std::string team, std::size_t capacity)
    : out_(out), team_(std::move(team)), capacity_(capacity == 0 ? 1 : capacity) {
  writer_ = std::thread([this] { run_writer(); });
}

Telemetry::~Telemetry() {
  if (writer_.joinable()) {
    finish(last_cycle_);
  }
}

bool Telemetry::emit(std::string_view name, int cycle, nlohmann::json fields) {
  if (!fields.is_object()) {
    fields = nlohmann::json::object();
  }
  fields["event"] = name;
  fields["cycle"] = cycle;
  fields["team"] = team_;
  fields["robot"] = robot_.load();
  {
    // Held only to push: the decision thread never waits for the stream.
    std::lock_guard lock(mutex_);
    if (stopping_) {
      return false;
    }
    last_cycle_ = cycle;
    if (queue_.size() >= capacity_) {
      ++dropped_;
      ++unreported_drops_;
      return false;
    }
    if (unreported_drops_ > 0 && queue_.size() + 1 < capacity_) {
      // Report the drops ahead of the event that found room again, so the
      // overflow is visible while the match runs, not only at the end.
      queue_.push_back(nlohmann::json{{"event", "telemetry_overflow"},
                                      {"cycle", cycle},
                                      {"team", team_},
                                      {"robot", robot_.load()},
                                      {"dropped", unreported_drops_},
                                      {"dropped_total", dropped_}});
      unreported_drops_ = 0;
    }
    queue_.push_back(std::move(fields));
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
    if (queue_.empty()) {
      return;
    }
    flush_pending_ = true;
  }
  wake_.notify_one();
}

bool Telemetry::writer_due() const {
  if (stopping_) {
    return true;
  }
  if (queue_.empty()) {
    return false;
  }
  return !flushed_by_caller_ || flush_pending_ ||
         queue_.size() >= std::max<std::size_t>(1, capacity_ / 2);
}

void Telemetry::run_writer() {
  std::deque<nlohmann::json> batch;
  while (true) {
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [this] { return writer_due(); });
      if (queue_.empty() && stopping_) {
        return;
      }
      flush_pending_ = false;
      // Take the whole queue at once so emit() finds room again while we
      // write (which may block on a slow reader of the pipe).
      batch.swap(queue_);
    }
    for (const auto& event : batch) {
      write_line(event);
      sent_.fetch_add(1);
    }
    out_.flush();
    batch.clear();
  }
}

void Telemetry::write_line(const nlohmann::json& event) {
  // Invalid UTF-8 (a garbled heard text) is replaced, never thrown.
  out_ << event.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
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
  write_line(end);
  out_.flush();
}

TelemetryCounts Telemetry::counts() const {
  std::lock_guard lock(mutex_);
  return {sent_.load(), dropped_};
}

}  // namespace hamr::agent::telemetry
