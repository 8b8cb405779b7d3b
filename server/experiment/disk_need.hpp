#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "server/experiment/plan.hpp"

namespace hamr::server::experiment {

// What playing a plan writes to disk, estimated per player and cycle from
// full-length 11-v-11 games of thesis-ch5 (docs/experiments.md, "Disk"):
// 41 MB of database and 29 MB of game logs (RCG, RCL) a game of 6000
// cycles.
inline constexpr std::uintmax_t kDatabaseBytesPerPlayerCycle = 311;
inline constexpr std::uintmax_t kLogBytesPerPlayerCycle = 220;

struct DiskNeed {
  std::uintmax_t database_bytes = 0;
  std::uintmax_t log_bytes = 0;
};

// The estimate for every game of `plan` (two halves of `half_time` seconds,
// 10 cycles a second, both teams' players).
[[nodiscard]] DiskNeed estimate_disk_need(const Plan& plan);

// A filesystem's identity and room, as the warnings need them.
struct FilesystemRoom {
  std::uintmax_t device = 0;
  std::uintmax_t available_bytes = 0;
};
// Asks the operating system about the filesystem holding a path (its
// nearest existing ancestor); nullopt when it cannot say.
using RoomProbe = std::function<std::optional<FilesystemRoom>(const std::filesystem::path&)>;
[[nodiscard]] std::optional<FilesystemRoom> probe_room(const std::filesystem::path& path);

// One warning for each filesystem (the database's, the game logs') with
// less room available than the plan's estimate puts on it: the database
// and the logs add up when they share one. An empty `database` (an
// in-memory store) needs no room.
[[nodiscard]] std::vector<std::string> disk_warnings(const DiskNeed& need,
                                                     const std::filesystem::path& database,
                                                     const std::filesystem::path& logs,
                                                     const RoomProbe& probe = probe_room);

}  // namespace hamr::server::experiment
