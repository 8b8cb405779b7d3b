#pragma once

#include "agent/controller/behavior_set.hpp"
#include "agent/controller/behaviors/align_neck_with_body.hpp"
#include "agent/controller/behaviors/block_ball_holder.hpp"
#include "agent/controller/behaviors/body_model.hpp"
#include "agent/controller/behaviors/catch_ball.hpp"
#include "agent/controller/behaviors/choose_view_width.hpp"
#include "agent/controller/behaviors/scan_field.hpp"
#include "agent/controller/behaviors/clear_ball.hpp"
#include "agent/controller/behaviors/defend_goal_line.hpp"
#include "agent/controller/behaviors/direct_pass.hpp"
#include "agent/controller/behaviors/dribble.hpp"
#include "agent/controller/behaviors/freeze_ball.hpp"
#include "agent/controller/behaviors/go_to.hpp"
#include "agent/controller/behaviors/hold_ball.hpp"
#include "agent/controller/behaviors/intercept.hpp"
#include "agent/controller/behaviors/intercept_close.hpp"
#include "agent/controller/behaviors/intercept_scoring_attempt.hpp"
#include "agent/controller/behaviors/kick_ball_close_to_body.hpp"
#include "agent/controller/behaviors/kick_to.hpp"
#include "agent/controller/behaviors/leading_pass.hpp"
#include "agent/controller/behaviors/mark.hpp"
#include "agent/controller/behaviors/move_to_pos.hpp"
#include "agent/controller/behaviors/move_to_pos_along_line.hpp"
#include "agent/controller/behaviors/outplay_opponent.hpp"
#include "agent/controller/behaviors/search_ball.hpp"
#include "agent/controller/behaviors/tackle.hpp"
#include "agent/controller/behaviors/teleport_to_pos.hpp"
#include "agent/controller/behaviors/through_pass.hpp"
#include "agent/controller/behaviors/turn_neck_to_object.hpp"
#include "agent/controller/behaviors/turn_with_ball_to.hpp"
#include "agent/controller/composite.hpp"
#include "agent/coordinator/task.hpp"
#include "agent/sequencer/behavior_set_kind.hpp"
#include "agent/sequencer/play.hpp"
#include "agent/sequencer/replan_reason.hpp"
#include "agent/sequencer/set_play_defence.hpp"

#include <deque>
#include <optional>
#include <string>
#include <vector>

namespace hamr::agent::sequencer {

// The Sequencer layer (thesis §4.2.2): the container of every behavior and
// the one who picks which of them are candidates. Each cycle check() looks
// for replanning triggers (to alert the Deliberator) and run_play() fills
// the root Composite (utility fusion per channel) with the candidates the
// current Play and situation call for, runs it and returns the merged vote.
//
// Owns the robot's BodyModel, the behaviors (in a BehaviorSet) and the
// current Play; neither copyable nor movable (the behaviors point at the
// model). Not thread-safe: it runs on the agent's decision thread.
class Sequencer {
 public:
  // Cycles of one movement behavior winning without 0.5 m of progress that
  // count as stuck, and the alternation length that counts as looping.
  static constexpr int kStuckCycles = 30;
  static constexpr double kStuckDistance = 0.5;
  static constexpr int kLoopCycles = 12;
  // Weight of the behavior executing an awarded task.
  static constexpr double kTaskWeight = 1.5;

  explicit Sequencer(controller::behaviors::BodyModel model);
  Sequencer(const Sequencer&) = delete;
  Sequencer& operator=(const Sequencer&) = delete;

  // The robot's physics; assign a new one when the player type changes.
  [[nodiscard]] controller::behaviors::BodyModel& model() { return model_; }

  // Makes `play` the current play (from the Deliberator) and forgets the
  // stuck/loop history.
  void set_play(const Play& play);
  [[nodiscard]] const std::optional<Play>& play() const { return play_; }

  // The opponent the Coordinator's marking assignment gave us (0 = none).
  void set_mark(int opponent_unum) { mark_.set_opponent(opponent_unum); }
  // The injected task this robot was awarded and now executes (nothing when
  // none): mark, guard, goto, intercept, defend_goal, pass_to. Team goals
  // (formation, play) are the Deliberator's and are ignored here.
  void set_task(std::optional<coordinator::Task> task) { task_ = std::move(task); }
  [[nodiscard]] const std::optional<coordinator::Task>& task() const { return task_; }

  // The behavior set the last run_play activated (nothing before the
  // first play).
  [[nodiscard]] const std::optional<BehaviorSetKind>& active_set() const { return active_set_; }
  // Activates `kind` in open play instead of the set the situation calls
  // for (the LMA baseline's hearer activating the complement of a
  // team-mate's set), through cycle `until_cycle`, or until the situation
  // calls for a different set than when `kind` was first applied. Only the
  // open-play sets of a field player (attack, chase, mark, support, cover)
  // can be imposed; the goalie and set plays ignore it. A later call
  // replaces an earlier one.
  void impose_set(BehaviorSetKind kind, int until_cycle);

  // The replanning trigger in `state`, checked in this order: no play, play
  // type no longer fits the situation, play done, deadline passed, stuck,
  // looping; nothing when the play can go on. Updates the play's done flag.
  [[nodiscard]] std::optional<ReplanReason> check(const controller::State& state);

  // Fills the root with this cycle's candidates, runs it and returns the
  // merged vote (the empty vote without a play). Always: the two neck
  // behaviors and search_ball; then before kick-off and after a
  // goal teleport_to_pos; in stoppages (rcss::ignores_kicks) move_to_pos
  // clear of the ball; in set plays the taker's go_to_ball or kicks (no
  // dribbling), the others' move_to_pos (clear of the ball in theirs) and
  // mark, or in their free kicks, kick-ins and corners in our half their
  // SetPlayDefence duty (set_play_guard to the wall or a marking spot, else
  // move_to_pos home); in open play the awarded task's behavior (weight kTaskWeight),
  // then for a goalie catching and keeping goal, with the ball the kicking
  // behaviors, without it intercepting (the fastest, a contender, or a presser in
  // RECLAIM_BALL), defending and move_to_pos. Records the body winner for
  // stuck and loop detection.
  controller::Vote run_play(const controller::State& state);

  // The home position of `unum` in the current play's formation for
  // `state`'s ball and offside line (the kickoff formation without a play);
  // in DRIVE and SCORING the forwards run up to 10 m ahead of the ball and
  // the midfielders to 6 m behind it, never past offside_line − 1.
  [[nodiscard]] Eigen::Vector2d home(const controller::State& state, int unum) const;
  // Our goal kick or the goalie's free kick: the team-mate the taker kicks
  // long to (of the homes at least 15 m out on the ball's side, the
  // furthest up), 0 when the formation has none.
  [[nodiscard]] int long_kick_receiver(const controller::State& state) const;

  // Names of the candidates of the last run_play, in insertion order.
  [[nodiscard]] std::vector<std::string> candidate_names() const;
  // The tree with each node's last vote (BehaviorSet::describe).
  [[nodiscard]] std::string describe() const { return set_.describe(); }
  // The root composite, for inspection.
  [[nodiscard]] const controller::Composite& root() const { return *root_; }

 private:
  struct Step {
    int cycle = 0;
    Eigen::Vector2d position{0.0, 0.0};
    std::string winner;
    bool movement = false;
  };

  void add(controller::Behavior& behavior, double weight = 1.0);
  void add_with_ball(const controller::State& state, bool set_play);
  void add_goalie(const controller::State& state);
  void add_set_play(const controller::State& state, PlayType type);
  // Their free kick, kick-in or corner with the ball in our half: this
  // robot's SetPlayDuty (wall, marking a likely receiver, or its home).
  void add_set_play_defence(const controller::State& state);
  void add_open_play(const controller::State& state);
  void add_task(const controller::State& state);
  // The open-play set the situation calls for a field player.
  [[nodiscard]] BehaviorSetKind open_play_set(const controller::State& state) const;
  // The ball is in our kickable area and the set-play rules let us touch
  // it (WorldState::self_may_touch_ball).
  [[nodiscard]] bool may_kick(const controller::State& state) const;
  // We took our set play's kick and no other player has touched the ball
  // since: we do not go after it (a touch after a dash is a free-kick fault).
  [[nodiscard]] static bool took_set_play_kick(const controller::State& state);
  // Whether this field player goes for the ball: the team's fastest to it,
  // within 3 cycles of the fastest while reclaiming it, or within 2 of him
  // and before every opponent; never a set play's taker who may not touch
  // it yet.
  [[nodiscard]] static bool chases(const controller::State& state, PlayType type);
  // True unless our assigned opponent is known and more than 15 m from our
  // home (then open play leaves him to the team-mates of his zone).
  [[nodiscard]] bool marks_in_zone(const controller::State& state) const;
  // Whether this field player is one of the two nearest the ball while an
  // opponent controls it within 32 m of our goal (the first is the
  // chaser): then it blocks too, further down the holder's line to goal.
  [[nodiscard]] bool second_blocker(const controller::State& state) const;
  // The candidates of an imposed set.
  void add_imposed(const controller::State& state, BehaviorSetKind kind);
  [[nodiscard]] int taker(const controller::State& state) const;
  // `home` kept clear of the ball by the kick-off distance during their
  // set plays.
  [[nodiscard]] Eigen::Vector2d clear_of_ball(const controller::State& state,
                                              const Eigen::Vector2d& home) const;
  // The head after this cycle's body turn: turn_neck_to_object's neck
  // aimed against the body as it will be (the head turns with the body,
  // so the neck it chose against the body as it is would look the turn's
  // angle beside the ball: a goalie turning to its stance lost the ball and
  // then searched for it); while search_ball turns the body no neck
  // command, so the view sweeps with it (a neck kept on the stale ball
  // held the view on one direction while the body spun, for up to 86
  // cycles). Another neck behavior's choice stays.
  void aim_head_after_turn(const controller::State& state, controller::Vote& vote) const;
  void record(const controller::State& state);
  [[nodiscard]] bool stuck() const;
  [[nodiscard]] bool looping() const;

  controller::behaviors::BodyModel model_;
  controller::BehaviorSet set_;
  controller::Composite* root_ = nullptr;
  controller::behaviors::GoTo& go_to_;
  controller::behaviors::GoTo& go_to_ball_;
  controller::behaviors::MoveToPos& move_to_pos_;
  controller::behaviors::MoveToPosAlongLine& along_line_;
  controller::behaviors::TeleportToPos& teleport_;
  controller::behaviors::SearchBall& search_ball_;
  controller::behaviors::TurnNeckToObject& turn_neck_;
  controller::behaviors::ChooseViewWidth& choose_view_;
  controller::behaviors::ScanField& scan_field_;
  controller::behaviors::AlignNeckWithBody& align_neck_;
  controller::behaviors::Intercept& intercept_;
  controller::behaviors::InterceptClose& intercept_close_;
  controller::behaviors::KickTo& shoot_;
  controller::behaviors::KickBallCloseToBody& close_to_body_;
  controller::behaviors::TurnWithBallTo& turn_with_ball_;
  controller::behaviors::HoldBall& hold_ball_;
  controller::behaviors::FreezeBall& freeze_ball_;
  controller::behaviors::Dribble& dribble_;
  controller::behaviors::DirectPass& direct_pass_;
  controller::behaviors::LeadingPass& leading_pass_;
  controller::behaviors::ThroughPass& through_pass_;
  controller::behaviors::OutplayOpponent& outplay_;
  controller::behaviors::ClearBall& clear_ball_;
  controller::behaviors::Mark& mark_;
  controller::behaviors::Mark& task_mark_;
  controller::behaviors::DefendGoalLine& defend_goal_line_;
  controller::behaviors::InterceptScoringAttempt& intercept_shot_;
  controller::behaviors::CatchBall& catch_ball_;
  controller::behaviors::Tackle& tackle_;
  controller::behaviors::BlockBallHolder& block_;
  controller::behaviors::GoTo& set_play_guard_;

  std::optional<Play> play_;
  std::optional<coordinator::Task> task_;
  std::optional<BehaviorSetKind> active_set_;
  std::optional<BehaviorSetKind> imposed_;
  int imposed_until_ = -1;
  // What the situation called for when the imposed set was first applied.
  std::optional<BehaviorSetKind> imposed_over_;
  std::deque<Step> history_;
};

}  // namespace hamr::agent::sequencer
