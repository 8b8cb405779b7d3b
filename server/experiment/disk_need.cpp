#include "server/experiment/disk_need.hpp"

#include <sys/stat.h>

#include <fmt/format.h>

namespace hamr::server::experiment {

namespace {

constexpr std::uintmax_t kCyclesPerSecond = 10;

// "9.0 GB", "76.5 TB".
std::string size_text(std::uintmax_t bytes) {
  const double value = static_cast<double>(bytes);
  return value >= 1e12 ? fmt::format("{:.1f} TB", value / 1e12)
                       : fmt::format("{:.1f} GB", value / 1e9);
}

}  // namespace

DiskNeed estimate_disk_need(const Plan& plan) {
  DiskNeed need;
  for (const auto& arm : plan.arms) {
    const auto cycles = 2 * static_cast<std::uintmax_t>(arm.config.half_time) * kCyclesPerSecond;
    const auto players =
        static_cast<std::uintmax_t>(arm.config.left.players + arm.config.right.players);
    const auto player_cycles = static_cast<std::uintmax_t>(arm.games) * cycles * players;
    need.database_bytes += player_cycles * kDatabaseBytesPerPlayerCycle;
    need.log_bytes += player_cycles * kLogBytesPerPlayerCycle;
  }
  return need;
}

std::optional<FilesystemRoom> probe_room(const std::filesystem::path& path) {
  std::error_code error;
  std::filesystem::path existing = std::filesystem::absolute(path, error);
  if (error) {
    return std::nullopt;
  }
  while (!std::filesystem::exists(existing, error) && existing.has_parent_path() &&
         existing != existing.parent_path()) {
    existing = existing.parent_path();
  }
  struct stat info {};
  if (::stat(existing.c_str(), &info) != 0) {
    return std::nullopt;
  }
  const auto space = std::filesystem::space(existing, error);
  if (error) {
    return std::nullopt;
  }
  return FilesystemRoom{static_cast<std::uintmax_t>(info.st_dev), space.available};
}

std::vector<std::string> disk_warnings(const DiskNeed& need,
                                       const std::filesystem::path& database,
                                       const std::filesystem::path& logs,
                                       const RoomProbe& probe) {
  std::vector<std::string> warnings;
  const auto warn = [&](const std::optional<FilesystemRoom>& room,
                        const std::filesystem::path& where, std::uintmax_t needed,
                        const std::string& what) {
    if (room && room->available_bytes < needed) {
      warnings.push_back(fmt::format(
          "the plan writes about {} ({}) where {} is, which has {} free: it may fill before "
          "the plan ends",
          size_text(needed), what, where.string(), size_text(room->available_bytes)));
    }
  };
  const auto database_room = database.empty() ? std::nullopt : probe(database);
  const auto log_room = probe(logs);
  if (database_room && log_room && database_room->device == log_room->device) {
    warn(log_room, logs, need.database_bytes + need.log_bytes,
         fmt::format("database {}, game logs {}", size_text(need.database_bytes),
                     size_text(need.log_bytes)));
  } else {
    warn(database_room, database, need.database_bytes, "database");
    warn(log_room, logs, need.log_bytes, "game logs");
  }
  return warnings;
}

}  // namespace hamr::server::experiment
