#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <string>
#include <tuple>

namespace hamr::server::store {

// Counts messages per (match, side, layer, direction) as telemetry is
// ingested, so the summary reads a handful of counter rows instead of
// scanning the messages table.
//
// A heard message carries no layer: it counts under the layer of the say it
// repeats — the latest say seen of the same text by the robot it was heard
// from, at most two cycles before the heard cycle — else under "unknown".
// A heard that arrives before that say (robots' lines interleave in the
// writer queue) counts under "unknown" at once and moves to the say's layer
// when the say arrives. Says are remembered for the last kSayMemoryCycles
// cycles of each sender, unresolved heards for at most kPendingHeard per
// sender and only while a matching say can still come (a sender's lines come
// in cycle order).
//
// Holds only counts not yet written (deltas, taken by take()) and the recent
// says/heards; forget() drops a match that is over. Not thread-safe: the
// writer thread's Recorder owns it.
class MessageTally {
 public:
  // (match, side, layer, direction) -> count change.
  using Key = std::tuple<std::int64_t, std::string, std::string, std::string>;
  using Deltas = std::map<Key, std::int64_t>;

  static constexpr int kHeardWindowCycles = 2;
  static constexpr int kSayMemoryCycles = 64;
  static constexpr std::size_t kPendingHeard = 256;
  static constexpr const char* kUnknownLayer = "unknown";

  // Robot `unum` of `side` said `text` on `layer` at `cycle`.
  void said(std::int64_t match, const std::string& side, int unum, int cycle,
            const std::string& text, const std::string& layer);

  // The same say remembered without counting it: a count over a cycle
  // window recalls the says of the kHeardWindowCycles cycles before it, so
  // the heards in the window that repeat them get their layer.
  void recall(std::int64_t match, const std::string& side, int unum, int cycle,
              const std::string& text, const std::string& layer);

  // A message on `layer` was blocked.
  void blocked(std::int64_t match, const std::string& side, const std::string& layer);

  // A robot of `side` heard `text` from team-mate `from` at `cycle`.
  void heard(std::int64_t match, const std::string& side, int from, int cycle,
             const std::string& text);

  // The count changes since the last take(); entries may be negative (a
  // heard moved out of "unknown") and sum to the messages counted.
  [[nodiscard]] Deltas take();

  // Drops the remembered says and heards of `match` (its counts stay in
  // the deltas until take()).
  void forget(std::int64_t match);

 private:
  using Sender = std::tuple<std::int64_t, std::string, int>;
  struct Say {
    int cycle;
    std::string text;
    std::string layer;
  };
  struct Heard {
    int cycle;
    std::string text;
  };
  struct Memory {
    std::deque<Say> says;         // cycle order
    std::deque<Heard> unresolved;  // counted under "unknown"
  };

  Deltas deltas_;
  std::map<Sender, Memory> senders_;
};

}  // namespace hamr::server::store
