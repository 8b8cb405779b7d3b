#include "sim/log/log_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <utility>

#include <fmt/format.h>

namespace hamr::sim::log {

LogFile::LogFile(LogFile&& other) noexcept
    : file_(std::exchange(other.file_, nullptr)),
      path_(std::move(other.path_)),
      buffer_(std::move(other.buffer_)) {}

LogFile& LogFile::operator=(LogFile&& other) noexcept {
  if (this != &other) {
    close();
    file_ = std::exchange(other.file_, nullptr);
    path_ = std::move(other.path_);
    buffer_ = std::move(other.buffer_);
  }
  return *this;
}

LogFile::~LogFile() { close(); }

tl::expected<LogFile, std::string> LogFile::open(const std::string& path) {
  const std::filesystem::path fs_path(path);
  if (fs_path.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(fs_path.parent_path(), ec);
    if (ec) {
      return tl::make_unexpected(
          fmt::format("cannot create log directory {}: {}", fs_path.parent_path().string(),
                      ec.message()));
    }
  }
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) {
    return tl::make_unexpected(fmt::format("cannot open log file {}: {}", path,
                                           std::strerror(errno)));
  }
  LogFile log;
  log.file_ = file;
  log.path_ = path;
  log.buffer_.reserve(kFlushSize * 2);
  return log;
}

void LogFile::commit() {
  if (buffer_.size() >= kFlushSize) {
    flush();
  }
}

void LogFile::append(std::string_view text) {
  buffer_ += text;
  commit();
}

void LogFile::flush() {
  if (file_ == nullptr) {
    return;
  }
  if (!buffer_.empty()) {
    std::fwrite(buffer_.data(), 1, buffer_.size(), file_);
    buffer_.clear();
  }
  std::fflush(file_);
}

void LogFile::close() {
  if (file_ == nullptr) {
    return;
  }
  flush();
  std::fclose(file_);
  file_ = nullptr;
}

tl::expected<void, std::string> LogFile::close_and_rename(const std::string& new_path) {
  close();
  std::error_code ec;
  std::filesystem::rename(path_, new_path, ec);
  if (ec) {
    return tl::make_unexpected(
        fmt::format("cannot rename {} to {}: {}", path_, new_path, ec.message()));
  }
  path_ = new_path;
  return {};
}

}  // namespace hamr::sim::log
