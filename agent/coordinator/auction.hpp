#pragma once

#include "agent/coordinator/messages.hpp"
#include "agent/coordinator/task.hpp"

#include <tl/expected.hpp>

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace hamr::agent::coordinator {

struct AuctionParams {
  // Cycles a bidding round stays open before the award is computed.
  int bidding_cycles = 3;
  // A team-mate not heard from for more than this many cycles is presumed
  // dead: it cannot win, and a task it holds is re-auctioned. With hear_max
  // 1 a robot hears one team-mate per cycle, so keep this well above 10.
  int silence_cycles = 50;
};

enum class AuctionError {
  // A task with this id is already known.
  DuplicateTask,
  // id outside 0..99, robots_needed < 1 or deadline_cycles < 0.
  InvalidTask,
};

std::string_view to_string(AuctionError error);

// One change in a task's life, for telemetry (`task_state`, `award`).
struct TaskEvent {
  int task = 0;
  int cycle = 0;
  // nullopt for the event that creates the task.
  std::optional<TaskState> from;
  TaskState to = TaskState::Queued;
  // The assignees after the change (empty unless awarded or underway).
  std::vector<int> assignees;
  // True on an award that replaces an earlier award (a reassignment).
  bool reassigned = false;
  // Why, e.g. "awarded", "assignee 7 silent", "assignee 7 failed",
  // "assignee 7 preempted", "completed by 7", "deadline", "cancelled",
  // "no robot left".
  std::string reason;
};

// The decentralised task auction of one robot's Coordinator. Every robot
// runs its own Auction over the same tasks and the bids it heard; because
// the award is a pure function of those bids (utility, highest first, ties
// to the lower uniform number) and of who is alive, robots that heard the
// same bids compute the same allocation without an auctioneer.
//
// A task is queued on arrival, opens bidding at the next step, and after
// `bidding_cycles` goes to the `robots_needed` best positive bids of live
// robots that have not failed it and are not busy with a task of higher
// rank (priority, then lower id). It is underway once every assignee has
// been heard from since the award (ourselves at once); it is completed when
// any robot reports it done, and goes back to bidding when an assignee
// falls silent, reports failure or is preempted; that new round starts with
// no bids (each round is decided by the bids said in it). It fails when it
// has been failed and no other robot bids, and expires at its deadline.
//
// Robots agree only if they heard the same bids: the Coordinator makes the
// round long enough for every bid to reach every robot (one speaker per
// cycle, in turns), and revise() settles a disagreement when the holder's
// repeated bid is heard.
//
// Bids are the quantised wire utilities (0..99). Inputs are applied at
// once; events accumulate until the next step(). All time is in cycles.
// Not thread-safe: owned and driven by the Coordinator.
class Auction {
 public:
  // `self_unum` is this robot (always alive to itself).
  explicit Auction(int self_unum, AuctionParams params = {});

  // Adds a task that arrived at `cycle` (from the manager or a team-mate).
  [[nodiscard]] tl::expected<void, AuctionError> add_task(const Task& task, int cycle);

  // Proof of life: any message from team-mate `unum` heard at `cycle`.
  void record_heard(int unum, int cycle);
  // `unum` bids `utility` (0..99) for `task` (its latest bid counts). Also
  // proof of life. Ignored for unknown or finished tasks.
  void record_bid(int task, int unum, int utility, int cycle);
  // `unum` reports `task` completed or failed. Also proof of life.
  void record_report(int task, int unum, TaskOutcome outcome, int cycle);
  // Withdraws `task` (manager's cancel_task): it fails as "cancelled".
  void cancel(int task, int cycle);
  // A bid heard after the round closed can show that an award was wrong (a
  // robot that missed the best bid awarded the task to itself or to a
  // weaker bidder): re-runs the award of an awarded or underway `task` with
  // the bids known now and, if the winners differ, re-awards it (event
  // reason "revised", reassigned). No effect on other states.
  void revise(int task, int cycle);

  // Advances every task to `cycle`, in rank order, and returns all events
  // since the last step (in the order they happened).
  [[nodiscard]] std::vector<TaskEvent> step(int cycle);

  [[nodiscard]] const Task* task(int id) const;
  [[nodiscard]] std::optional<TaskState> state(int task) const;
  [[nodiscard]] std::vector<int> assignees(int task) const;
  // The latest bid of `unum` for `task`.
  [[nodiscard]] std::optional<int> bid(int task, int unum) const;
  // Tasks open for bidding on which we have not bid since the round opened,
  // by rank: the Coordinator computes and says a bid for each.
  [[nodiscard]] std::vector<int> tasks_needing_bid() const;
  // Unfinished tasks awarded to us, by rank: the Sequencer works on the first.
  [[nodiscard]] std::vector<int> own_tasks() const;

 private:
  struct Bid {
    int utility = 0;
    int cycle = 0;
  };

  struct Entry {
    Task task;
    int arrival = 0;
    TaskState state = TaskState::Queued;
    int round_start = 0;
    int award_cycle = -1;
    bool awarded_before = false;
    std::vector<int> assignees;
    std::map<int, Bid> bids;
    std::set<int> failed;
  };

  [[nodiscard]] bool alive(int unum, int cycle) const;
  [[nodiscard]] std::vector<Entry*> by_rank();
  void transition(Entry& entry, TaskState to, int cycle, std::string reason, bool reassigned = false);
  void reopen(Entry& entry, int cycle, std::string reason);
  void try_award(Entry& entry, int cycle, const std::set<int>& busy);

  int self_;
  AuctionParams params_;
  std::map<int, Entry> tasks_;
  std::map<int, int> last_heard_;
  std::vector<TaskEvent> pending_;
};

}  // namespace hamr::agent::coordinator
