#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace hamr::sim::net {

// rcssserver's per-client zlib compression (`(compression L)`, spec §0.1).
// rcssserver deflates every datagram it sends to such a client as a zlib
// stream of its own, ended with a sync flush (rcss::gz::gzstreambuf resets
// the stream after each message), and inflates every datagram it receives
// from the client the same way. Stateless functions; thread-safe.

// `bytes` compressed at `level` (0…9) into one self-contained zlib stream
// with a Z_SYNC_FLUSH ending, as rcssserver sends it.
[[nodiscard]] std::string compress(std::string_view bytes, int level);

// The text of one datagram a compressing client sent, or nothing when it is
// not a zlib stream (rcssserver then ignores the datagram).
[[nodiscard]] std::optional<std::string> decompress(std::string_view bytes);

}  // namespace hamr::sim::net
