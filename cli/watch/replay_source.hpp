#pragma once

#include <cstddef>
#include <optional>
#include <variant>

#include <nlohmann/json.hpp>
#include <tl/expected.hpp>

#include "cli/net/transport.hpp"

namespace hamr::cli::watch {

// Why a replay page could not be read: the manager's error answer (a
// non-2xx status, e.g. 404 log.not_found) or the transport's failure.
using ReplayError = std::variant<net::ApiResponse, net::TransportError>;

// The frames of a match that is over, in cycle order, read page by page
// from GET /api/v1/matches/{id}/frames (docs/api.md, Replay) as they are
// asked for: one page of kPageCycles cycles in memory at a time. Borrows
// the transport, which must outlive it. Not thread-safe.
class ReplaySource {
 public:
  static constexpr int kPageCycles = 300;

  // Frames from cycle `from` on.
  ReplaySource(net::Transport& transport, int match, int from = 0)
      : transport_(transport), match_(match), next_from_(from) {}

  // The next frame message (the stream's frame shape), nullopt after the
  // log's last frame.
  [[nodiscard]] tl::expected<std::optional<nlohmann::json>, ReplayError> next();

 private:
  net::Transport& transport_;
  int match_;
  std::optional<int> next_from_;
  nlohmann::json page_ = nlohmann::json::array();
  std::size_t at_ = 0;
};

}  // namespace hamr::cli::watch
