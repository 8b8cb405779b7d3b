#include "agent/telemetry/telemetry_sink.hpp"

#include <cerrno>

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

namespace hamr::agent::telemetry {
namespace {

bool same_file(const struct stat& a, const struct stat& b) {
  return a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

// Whether another of the standard descriptors is the same pipe as `fd`.
bool pipe_shared_with_std_descriptor(int fd, const struct stat& pipe) {
  for (int other = 0; other <= 2; ++other) {
    struct stat st {};
    if (other != fd && ::fstat(other, &st) == 0 && same_file(st, pipe)) {
      return true;
    }
  }
  return false;
}

bool is_dev_null(const struct stat& st) {
  struct stat null {};
  return S_ISCHR(st.st_mode) && ::stat("/dev/null", &null) == 0 && st.st_rdev == null.st_rdev;
}

}  // namespace

void StreamSink::write_all(std::string_view bytes) {
  out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out_.flush();
}

FdSink::FdSink(int fd) : fd_(fd) {
  struct stat st {};
  if (::fstat(fd_, &st) != 0) {
    return;
  }
  if (S_ISREG(st.st_mode) || is_dev_null(st)) {
    writes_now_ = true;
    return;
  }
  if (!S_ISFIFO(st.st_mode) || pipe_shared_with_std_descriptor(fd_, st)) {
    return;
  }
  const int flags = ::fcntl(fd_, F_GETFL);
  if (flags < 0) {
    return;
  }
  if ((flags & O_NONBLOCK) == 0) {
    if (::fcntl(fd_, F_SETFL, flags | O_NONBLOCK) != 0) {
      return;
    }
    saved_flags_ = flags;
  }
  writes_now_ = true;
}

FdSink::~FdSink() {
  if (saved_flags_) {
    ::fcntl(fd_, F_SETFL, *saved_flags_);
  }
}

std::optional<std::size_t> FdSink::write_now(std::string_view bytes) {
  if (!writes_now_) {
    return std::nullopt;
  }
  if (failed_) {
    return bytes.size();
  }
  // One write: what a full pipe did not take goes to the writer thread.
  while (true) {
    const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
    if (n >= 0) {
      return static_cast<std::size_t>(n);
    }
    if (errno == EINTR) {
      continue;
    }
    if (errno == EAGAIN || errno == EWOULDBLOCK) {
      return 0;
    }
    failed_ = true;
    return bytes.size();
  }
}

void FdSink::write_all(std::string_view bytes) {
  while (!bytes.empty() && !failed_) {
    const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
    if (n >= 0) {
      bytes.remove_prefix(static_cast<std::size_t>(n));
      continue;
    }
    if (errno == EINTR) {
      continue;
    }
    if (errno == EAGAIN || errno == EWOULDBLOCK) {
      // Our own O_NONBLOCK (or the pipe's owner's): wait for room.
      pollfd room{fd_, POLLOUT, 0};
      ::poll(&room, 1, -1);
      continue;
    }
    failed_ = true;
  }
}

}  // namespace hamr::agent::telemetry
