#include "agent/coordinator/auction.hpp"

#include <algorithm>
#include <utility>

namespace hamr::agent::coordinator {

namespace {

constexpr int kMaxTaskId = 99;

std::string about(std::string_view what, int unum) {
  return std::string(what) + ' ' + std::to_string(unum);
}

}  // namespace

std::string_view to_string(AuctionError error) {
  switch (error) {
    case AuctionError::DuplicateTask:
      return "duplicate_task";
    case AuctionError::InvalidTask:
      return "invalid_task";
  }
  return "invalid_task";
}

Auction::Auction(int self_unum, AuctionParams params) : self_(self_unum), params_(params) {}

tl::expected<void, AuctionError> Auction::add_task(const Task& task, int cycle) {
  if (task.id < 0 || task.id > kMaxTaskId || task.robots_needed < 1 || task.deadline_cycles < 0) {
    return tl::make_unexpected(AuctionError::InvalidTask);
  }
  if (tasks_.contains(task.id)) {
    return tl::make_unexpected(AuctionError::DuplicateTask);
  }
  Entry& entry = tasks_[task.id];
  entry.task = task;
  entry.arrival = cycle;
  pending_.push_back(TaskEvent{task.id, cycle, std::nullopt, TaskState::Queued, {}, false, "queued"});
  return {};
}

void Auction::record_heard(int unum, int cycle) {
  int& last = last_heard_[unum];
  last = std::max(last, cycle);
}

void Auction::record_bid(int task, int unum, int utility, int cycle) {
  record_heard(unum, cycle);
  const auto it = tasks_.find(task);
  if (it == tasks_.end() || is_terminal(it->second.state)) {
    return;
  }
  it->second.bids[unum] = Bid{std::clamp(utility, 0, 99), cycle};
}

void Auction::record_report(int task, int unum, TaskOutcome outcome, int cycle) {
  record_heard(unum, cycle);
  const auto it = tasks_.find(task);
  if (it == tasks_.end() || is_terminal(it->second.state)) {
    return;
  }
  Entry& entry = it->second;
  if (outcome == TaskOutcome::Completed) {
    transition(entry, TaskState::Completed, cycle, about("completed by", unum));
    return;
  }
  entry.failed.insert(unum);
  const auto held = std::find(entry.assignees.begin(), entry.assignees.end(), unum);
  if (held != entry.assignees.end()) {
    reopen(entry, cycle, about("assignee", unum) + " failed");
  }
}

void Auction::cancel(int task, int cycle) {
  const auto it = tasks_.find(task);
  if (it != tasks_.end() && !is_terminal(it->second.state)) {
    transition(it->second, TaskState::Failed, cycle, "cancelled");
  }
}

void Auction::revise(int task, int cycle) {
  const auto it = tasks_.find(task);
  if (it == tasks_.end()) {
    return;
  }
  Entry& entry = it->second;
  if (entry.state != TaskState::Awarded && entry.state != TaskState::Underway) {
    return;
  }
  std::vector<std::pair<int, int>> eligible;  // (utility, unum)
  for (const auto& [unum, bid] : entry.bids) {
    if (bid.utility > 0 && !entry.failed.contains(unum) && alive(unum, cycle)) {
      eligible.emplace_back(bid.utility, unum);
    }
  }
  // The same order as try_award, so every robot revises to the same winners.
  std::sort(eligible.begin(), eligible.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first > b.first : a.second < b.second;
  });
  const auto count = std::min(eligible.size(), static_cast<std::size_t>(entry.task.robots_needed));
  std::vector<int> winners;
  for (std::size_t i = 0; i < count; ++i) {
    winners.push_back(eligible[i].second);
  }
  std::vector<int> sorted_winners = winners;
  std::vector<int> sorted_current = entry.assignees;
  std::sort(sorted_winners.begin(), sorted_winners.end());
  std::sort(sorted_current.begin(), sorted_current.end());
  if (winners.empty() || sorted_winners == sorted_current) {
    return;
  }
  entry.assignees = winners;
  entry.award_cycle = cycle;
  transition(entry, TaskState::Awarded, cycle, "revised", true);
}

std::vector<TaskEvent> Auction::step(int cycle) {
  // Robots holding a task of higher rank than the one being processed.
  std::set<int> busy;
  for (Entry* entry : by_rank()) {
    if (is_terminal(entry->state)) {
      continue;
    }
    if (entry->task.deadline_cycles > 0 && cycle >= entry->arrival + entry->task.deadline_cycles) {
      transition(*entry, TaskState::Expired, cycle, "deadline");
      continue;
    }
    switch (entry->state) {
      case TaskState::Queued:
        entry->round_start = cycle;
        transition(*entry, TaskState::Bidding, cycle, "bidding");
        break;
      case TaskState::Bidding:
        try_award(*entry, cycle, busy);
        break;
      case TaskState::Awarded:
      case TaskState::Underway: {
        std::string lost;
        for (const int unum : entry->assignees) {
          if (!alive(unum, cycle)) {
            lost = about("assignee", unum) + " silent";
          } else if (busy.contains(unum)) {
            lost = about("assignee", unum) + " preempted";
          }
          if (!lost.empty()) {
            break;
          }
        }
        if (!lost.empty()) {
          reopen(*entry, cycle, lost);
          break;
        }
        const bool started = std::all_of(entry->assignees.begin(), entry->assignees.end(), [&](int unum) {
          const auto heard = last_heard_.find(unum);
          return unum == self_ || (heard != last_heard_.end() && heard->second > entry->award_cycle);
        });
        if (entry->state == TaskState::Awarded && started) {
          transition(*entry, TaskState::Underway, cycle, "started");
        }
        break;
      }
      case TaskState::Completed:
      case TaskState::Failed:
      case TaskState::Expired:
        break;
    }
    if (entry->state == TaskState::Awarded || entry->state == TaskState::Underway) {
      busy.insert(entry->assignees.begin(), entry->assignees.end());
    }
  }
  return std::exchange(pending_, {});
}

void Auction::try_award(Entry& entry, int cycle, const std::set<int>& busy) {
  if (cycle - entry.round_start < params_.bidding_cycles) {
    return;
  }
  std::vector<std::pair<int, int>> eligible;  // (utility, unum)
  bool anyone_else = false;
  for (const auto& [unum, bid] : entry.bids) {
    if (bid.utility <= 0 || entry.failed.contains(unum) || !alive(unum, cycle)) {
      continue;
    }
    anyone_else = true;
    if (!busy.contains(unum)) {
      eligible.emplace_back(bid.utility, unum);
    }
  }
  if (eligible.empty()) {
    if (!entry.failed.empty() && !anyone_else) {
      transition(entry, TaskState::Failed, cycle, "no robot left");
    }
    return;
  }
  // Highest utility first, ties to the lower uniform number.
  std::sort(eligible.begin(), eligible.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first > b.first : a.second < b.second;
  });
  const auto count = std::min(eligible.size(), static_cast<std::size_t>(entry.task.robots_needed));
  entry.assignees.clear();
  for (std::size_t i = 0; i < count; ++i) {
    entry.assignees.push_back(eligible[i].second);
  }
  entry.award_cycle = cycle;
  const bool reassigned = entry.awarded_before;
  entry.awarded_before = true;
  transition(entry, TaskState::Awarded, cycle, "awarded", reassigned);
}

void Auction::reopen(Entry& entry, int cycle, std::string reason) {
  entry.assignees.clear();
  // A new round is decided by the bids said in it: the old ones were made
  // from other positions, and one of them may be the lost assignee's.
  entry.bids.clear();
  entry.round_start = cycle;
  transition(entry, TaskState::Bidding, cycle, std::move(reason));
}

void Auction::transition(Entry& entry, TaskState to, int cycle, std::string reason, bool reassigned) {
  if (is_terminal(to)) {
    entry.assignees.clear();
  }
  pending_.push_back(TaskEvent{entry.task.id, cycle, entry.state, to, entry.assignees, reassigned,
                               std::move(reason)});
  entry.state = to;
}

bool Auction::alive(int unum, int cycle) const {
  if (unum == self_) {
    return true;
  }
  const auto it = last_heard_.find(unum);
  return it != last_heard_.end() && cycle - it->second <= params_.silence_cycles;
}

std::vector<Auction::Entry*> Auction::by_rank() {
  std::vector<Entry*> out;
  out.reserve(tasks_.size());
  for (auto& [id, entry] : tasks_) {
    out.push_back(&entry);
  }
  // tasks_ is ordered by id, so a stable sort on priority keeps lower ids first.
  std::stable_sort(out.begin(), out.end(),
                   [](const Entry* a, const Entry* b) { return a->task.priority > b->task.priority; });
  return out;
}

const Task* Auction::task(int id) const {
  const auto it = tasks_.find(id);
  return it == tasks_.end() ? nullptr : &it->second.task;
}

std::optional<TaskState> Auction::state(int task) const {
  const auto it = tasks_.find(task);
  if (it == tasks_.end()) {
    return std::nullopt;
  }
  return it->second.state;
}

std::vector<int> Auction::assignees(int task) const {
  const auto it = tasks_.find(task);
  return it == tasks_.end() ? std::vector<int>{} : it->second.assignees;
}

std::optional<int> Auction::bid(int task, int unum) const {
  const auto it = tasks_.find(task);
  if (it == tasks_.end()) {
    return std::nullopt;
  }
  const auto bid = it->second.bids.find(unum);
  if (bid == it->second.bids.end()) {
    return std::nullopt;
  }
  return bid->second.utility;
}

std::vector<int> Auction::tasks_needing_bid() const {
  std::vector<std::pair<const Entry*, int>> ranked;
  for (const auto& [id, entry] : tasks_) {
    if (entry.state != TaskState::Bidding) {
      continue;
    }
    const auto own = entry.bids.find(self_);
    if (own == entry.bids.end() || own->second.cycle < entry.round_start) {
      ranked.emplace_back(&entry, id);
    }
  }
  std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) {
    return a.first->task.priority > b.first->task.priority;
  });
  std::vector<int> out;
  for (const auto& [entry, id] : ranked) {
    out.push_back(id);
  }
  return out;
}

std::vector<int> Auction::own_tasks() const {
  std::vector<std::pair<const Entry*, int>> ranked;
  for (const auto& [id, entry] : tasks_) {
    if ((entry.state == TaskState::Awarded || entry.state == TaskState::Underway) &&
        std::find(entry.assignees.begin(), entry.assignees.end(), self_) != entry.assignees.end()) {
      ranked.emplace_back(&entry, id);
    }
  }
  std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) {
    return a.first->task.priority > b.first->task.priority;
  });
  std::vector<int> out;
  for (const auto& [entry, id] : ranked) {
    out.push_back(id);
  }
  return out;
}

}  // namespace hamr::agent::coordinator
