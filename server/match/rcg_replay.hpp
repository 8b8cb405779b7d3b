#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <tl/expected.hpp>

#include "server/match/frame.hpp"

namespace hamr::server::match {

// The frames of cycles from..to (inclusive) of a stored text RCG (ULG4/5/6,
// docs/game-log.md), as the live stream's frame messages carry them.
struct ReplayPage {
  // One frame per cycle, in cycle order: where a stoppage repeats a cycle,
  // the last show of that cycle (the position play resumes from).
  std::vector<Frame> frames;
  // The first cycle after `to` that the log shows, nullopt at its end.
  std::optional<int> next;
};

// With `step` > 1 the page holds one frame per `step` cycles: for each
// slot from + k * step, the first cycle at or after it (and before the next
// slot) that the log shows; the other shows are skipped unparsed.
// Reads the RCG at `path` with our MonitorParser (show, playmode and team
// lines; msg and parameter lines are skipped unparsed; shows before `from`
// are skipped by their time alone, so a page costs a scan of the file up to
// `to`, not a parse of it). `complete` false: the log is still being
// written, and a last line without its newline is not read yet.
// Errors: the file cannot be opened, it is no text RCG, or a line is not
// readable ("line 12: bad ball numbers").
[[nodiscard]] tl::expected<ReplayPage, std::string> read_replay_frames(
    const std::filesystem::path& path, int from, int to, bool complete = true, int step = 1);

}  // namespace hamr::server::match
