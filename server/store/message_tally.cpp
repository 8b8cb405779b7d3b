#include "server/store/message_tally.hpp"

#include <algorithm>
#include <iterator>
#include <utility>

namespace hamr::server::store {

namespace {

bool repeats(int say_cycle, int heard_cycle) {
  return say_cycle <= heard_cycle && say_cycle >= heard_cycle - MessageTally::kHeardWindowCycles;
}

}  // namespace

void MessageTally::said(std::int64_t match, const std::string& side, int unum, int cycle,
                        const std::string& text, const std::string& layer) {
  ++deltas_[{match, side, layer, "sent"}];
  recall(match, side, unum, cycle, text, layer);
}

void MessageTally::recall(std::int64_t match, const std::string& side, int unum, int cycle,
                          const std::string& text, const std::string& layer) {
  auto& memory = senders_[{match, side, unum}];
  auto& unresolved = memory.unresolved;
  // A say of this cycle resolves the heards it is repeated by; none older
  // than this cycle can be resolved by a later say.
  std::erase_if(unresolved, [&](const Heard& heard) {
    if (repeats(cycle, heard.cycle) && heard.text == text) {
      --deltas_[{match, side, kUnknownLayer, "heard"}];
      ++deltas_[{match, side, layer, "heard"}];
      return true;
    }
    return heard.cycle < cycle;
  });
  auto& says = memory.says;
  says.push_back({cycle, text, layer});
  while (!says.empty() && says.front().cycle < cycle - kSayMemoryCycles) says.pop_front();
}

void MessageTally::blocked(std::int64_t match, const std::string& side,
                           const std::string& layer) {
  ++deltas_[{match, side, layer, "blocked"}];
}

void MessageTally::heard(std::int64_t match, const std::string& side, int from, int cycle,
                         const std::string& text) {
  auto& memory = senders_[{match, side, from}];
  const auto& says = memory.says;
  const auto say = std::find_if(says.rbegin(), says.rend(), [&](const Say& said) {
    return repeats(said.cycle, cycle) && said.text == text;
  });
  if (say != says.rend()) {
    ++deltas_[{match, side, say->layer, "heard"}];
    return;
  }
  ++deltas_[{match, side, kUnknownLayer, "heard"}];
  // A say of this heard can only still come while the sender has not said
  // anything later than the heard cycle.
  if (!says.empty() && says.back().cycle > cycle) return;
  memory.unresolved.push_back({cycle, text});
  if (memory.unresolved.size() > kPendingHeard) memory.unresolved.pop_front();
}

MessageTally::Deltas MessageTally::take() { return std::exchange(deltas_, {}); }

void MessageTally::forget(std::int64_t match) {
  std::erase_if(senders_, [&](const auto& entry) { return std::get<0>(entry.first) == match; });
}

}  // namespace hamr::server::store
