#pragma once

#include "agent/controller/state.hpp"
#include "agent/controller/vote.hpp"
#include "agent/deliberator/goal.hpp"
#include "agent/sequencer/play.hpp"
#include "agent/sequencer/replan_reason.hpp"
#include "agent/sequencer/sequencer.hpp"

#include <tl/expected.hpp>

#include <optional>
#include <string>
#include <vector>

namespace hamr::agent::deliberator {

// What one Deliberator::step did: the vote to execute, and when the
// Sequencer asked for a new play, why and which play it got.
struct StepResult {
  controller::Vote vote;
  std::optional<sequencer::ReplanReason> replan;
  std::optional<sequencer::Play> play;
};

// The Deliberator layer (thesis §4.2.3): sets the play type, formation and
// preferred ball handler (gen_play), called only when the Sequencer asks for
// it, and decomposes injected team goals (`formation`, `play`) into tasks
// with priority and deadline, asking the Coordinator for help where a task
// needs more than one robot. It contains the Sequencer, so commands
// cascade: Deliberator → Play → Sequencer → behaviors.
//
// Owns the Sequencer (and through it the behaviors); neither copyable nor
// movable. Not thread-safe: it runs on the agent's decision thread.
class Deliberator {
 public:
  // Cycles a play lives before its deadline in open play and in set plays.
  static constexpr int kOpenPlayCycles = 300;
  static constexpr int kSetPlayCycles = 200;
  // Help requests carry task ids 50 + goal id + sub-task index (mod 100), so
  // every robot that decomposes the same goal asks for the same task.
  static constexpr int kHelpIdBase = 50;

  explicit Deliberator(controller::behaviors::BodyModel model);
  Deliberator(const Deliberator&) = delete;
  Deliberator& operator=(const Deliberator&) = delete;

  [[nodiscard]] sequencer::Sequencer& sequencer() { return sequencer_; }
  [[nodiscard]] const sequencer::Sequencer& sequencer() const { return sequencer_; }

  // The play for `state` (γ in the thesis): the set play the play mode
  // calls for, else the injected play goal when it fits, else from
  // possession and ball position (Drive, Scoring past x = 20, Trap when they
  // have it in their half and our line is up, ReclaimBall); the formation
  // the play type works best with (the injected formation goal overrides;
  // after Stuck or Looping the alternative for that type); the preferred
  // ball handler (set plays: the team-mate nearest the ball, the goalie for
  // goal kicks and after a catch; open play with the ball: the HLWM's
  // fastest team-mate); start now, deadline kOpenPlayCycles or
  // kSetPlayCycles ahead (an earlier goal deadline wins).
  [[nodiscard]] sequencer::Play gen_play(const controller::State& state,
                                         sequencer::ReplanReason reason) const;

  // Accepts an injected team goal (kind Formation with a known formation
  // name, or Play with a known play type) at `cycle`, replacing an earlier
  // goal of the same kind, and queues its help requests. Errors: "not a team
  // goal", "unknown formation NAME", "unknown play type NAME".
  [[nodiscard]] tl::expected<void, std::string> set_goal(const coordinator::Task& goal,
                                                         const controller::State& state);
  // The goal's sub-tasks for `state` (deterministic, so every robot gets
  // the same list): formation → a goto to this robot's home in that
  // formation; RECLAIM_BALL → a two-robot intercept (help) and defend_goal
  // for the centre back (3); TRAP → guard the line 6 m ahead of our defence
  // with four robots (help); DRIVE → two robots to support 10 m ahead of the
  // ball (help); SCORING → two robots to guard the penalty spot area
  // (help) and an intercept for the centre forward (10); set plays → none.
  [[nodiscard]] static std::vector<SubTask> decompose(const coordinator::Task& goal,
                                                      const controller::State& state);
  // Removes and returns the help requests queued since the last call (for
  // the Coordinator's auction).
  [[nodiscard]] std::vector<coordinator::Task> take_help_requests();
  // This robot's own sub-tasks of the active goals.
  [[nodiscard]] const std::vector<SubTask>& own_tasks() const { return own_tasks_; }

  // The task the Coordinator awarded this robot (nothing when none).
  void set_awarded_task(std::optional<coordinator::Task> task) { awarded_ = std::move(task); }

  // An appreciable change the Coordinator noticed (assignee silent, task
  // cancelled…): the next step() makes a new play even if the Sequencer
  // has no trigger (reason CoordinatorAlert).
  void alert() { alerted_ = true; }

  // One decision cycle: asks the Sequencer for a trigger (or takes a
  // pending alert), makes a new play when there is one, hands the Sequencer the task to execute (the awarded
  // one or this robot's own sub-task, higher priority first; awarded wins
  // ties) and runs the play.
  StepResult step(const controller::State& state);

 private:
  void drop_expired(int cycle);

  sequencer::Sequencer sequencer_;
  std::optional<Goal> formation_goal_;
  std::optional<Goal> play_goal_;
  std::vector<SubTask> own_tasks_;
  std::vector<coordinator::Task> help_requests_;
  std::optional<coordinator::Task> awarded_;
  bool alerted_ = false;
};

}  // namespace hamr::agent::deliberator
