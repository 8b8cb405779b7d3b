#include "agent/telemetry/control_reader.hpp"

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <cerrno>

namespace hamr::agent::telemetry {

ControlReader::ControlReader(int fd) : fd_(fd) {
  if (::pipe2(wake_, O_CLOEXEC) != 0) {
    wake_[0] = wake_[1] = -1;
  }
  reader_ = std::thread([this] { run(); });
}

ControlReader::~ControlReader() {
  if (wake_[1] >= 0) {
    const char byte = 'x';
    // Wakes the poll below; the thread then sees the pipe and returns.
    (void)::write(wake_[1], &byte, 1);
  }
  if (reader_.joinable()) {
    reader_.join();
  }
  for (int end : wake_) {
    if (end >= 0) {
      ::close(end);
    }
  }
}

std::vector<std::string> ControlReader::take_lines() {
  std::lock_guard lock(mutex_);
  std::vector<std::string> lines;
  lines.swap(lines_);
  return lines;
}

bool ControlReader::wait(std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  ready_.wait_for(lock, timeout, [this] { return !lines_.empty() || at_end_; });
  return !lines_.empty();
}

bool ControlReader::at_end() const {
  std::lock_guard lock(mutex_);
  return at_end_;
}

std::vector<std::string> ControlReader::take_lines_now() {
  {
    std::lock_guard reading(read_mutex_);
    if (!at_end() && !read_available()) {
      std::lock_guard lock(mutex_);
      at_end_ = true;
      ready_.notify_all();
    }
  }
  return take_lines();
}

bool ControlReader::read_available() {
  char buffer[4096];
  while (true) {
    pollfd entry{fd_, POLLIN, 0};
    const int ready = ::poll(&entry, 1, 0);
    if (ready < 0 && errno == EINTR) {
      continue;
    }
    if (ready <= 0) {
      return ready == 0;
    }
    // Readable: a read returns at once (data, or 0 at end of file).
    const auto got = ::read(fd_, buffer, sizeof(buffer));
    if (got < 0 && (errno == EINTR || errno == EAGAIN)) {
      continue;
    }
    if (got <= 0) {
      std::lock_guard lock(mutex_);
      if (!partial_.empty()) {
        lines_.push_back(std::move(partial_));
        partial_.clear();
      }
      return false;
    }
    std::vector<std::string> complete;
    for (std::size_t i = 0; i < static_cast<std::size_t>(got); ++i) {
      if (buffer[i] == '\n') {
        complete.push_back(std::move(partial_));
        partial_.clear();
      } else if (partial_.size() < kMaxLine) {
        partial_.push_back(buffer[i]);
      }
    }
    if (!complete.empty()) {
      std::lock_guard lock(mutex_);
      for (auto& line : complete) {
        lines_.push_back(std::move(line));
      }
      ready_.notify_all();
    }
  }
}

void ControlReader::run() {
  while (true) {
    pollfd entries[2] = {{fd_, POLLIN, 0}, {wake_[0], POLLIN, 0}};
    const int ready = ::poll(entries, wake_[0] >= 0 ? 2 : 1, -1);
    if (ready < 0) {
      if (errno == EINTR) {
        continue;
      }
      break;
    }
    if (entries[1].revents != 0) {
      return;
    }
    if (entries[0].revents == 0) {
      continue;
    }
    // take_lines_now() may have read it meanwhile: read_available() reads
    // only what is there.
    std::lock_guard reading(read_mutex_);
    if (!read_available()) {
      break;
    }
  }
  std::lock_guard lock(mutex_);
  at_end_ = true;
  ready_.notify_all();
}

}  // namespace hamr::agent::telemetry
