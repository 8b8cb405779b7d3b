#pragma once

#include <cstdio>
#include <string>
#include <string_view>

#include <tl/expected.hpp>

namespace hamr::sim::log {

// A text file written through an in-memory buffer: append() only copies into
// the buffer, which goes to disk when it passes kFlushSize, on flush() and on
// close(). Owns the FILE handle (closed by the destructor). Movable, not
// copyable; not thread-safe.
class LogFile {
 public:
  static constexpr std::size_t kFlushSize = 1 << 16;

  LogFile() = default;
  LogFile(const LogFile&) = delete;
  LogFile& operator=(const LogFile&) = delete;
  LogFile(LogFile&& other) noexcept;
  LogFile& operator=(LogFile&& other) noexcept;
  ~LogFile();

  // Creates the directories of `path` if needed and opens `path` for
  // writing (truncating). Error: a message naming the path.
  [[nodiscard]] static tl::expected<LogFile, std::string> open(const std::string& path);

  bool is_open() const { return file_ != nullptr; }
  const std::string& path() const { return path_; }

  // The buffer to append text to; call commit() after appending.
  std::string& buffer() { return buffer_; }
  // Writes the buffer to disk if it is larger than kFlushSize.
  void commit();
  void append(std::string_view text);

  // Writes everything buffered and flushes the FILE.
  void flush();

  // Flushes and closes. Does nothing if not open.
  void close();

  // Closes, then renames the file to `new_path`. Error: a message naming
  // both paths; the file keeps its old name.
  [[nodiscard]] tl::expected<void, std::string> close_and_rename(const std::string& new_path);

 private:
  std::FILE* file_ = nullptr;
  std::string path_;
  std::string buffer_;
};

}  // namespace hamr::sim::log
