#include "agent/sequencer/sequencer.hpp"

#include "agent/controller/arbiters/utility_fusion.hpp"
#include "agent/controller/behaviors/situation.hpp"
#include "rcss/geometry/field.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <set>
#include <utility>

namespace hamr::agent::sequencer {

namespace beh = controller::behaviors;
using controller::State;
using controller::Vote;
using world::PlaySituation;
using world::Possession;

namespace {

// Stand this far from the ball in their set plays (a little beyond the
// kick-off clear distance the referee enforces).
constexpr double kSetPlayClearance = rcss::geometry::kKickOffClearDistance + 1.0;
// In a Trap the back four step up this far.
constexpr double kTrapStepUp = 6.0;
// In open play a robot marks its assigned opponent only while he is this
// close to the robot's home: following him anywhere emptied our box.
constexpr double kMarkZone = 15.0;
// With an opponent on the ball within this of our goal, the second field
// player nearest the ball blocks him too (BlockBallHolder: a spot further
// down his line to our goal than the first's), and team-mates' estimates
// older than kTeammateMaxAge cycles are not counted as nearer.
constexpr double kSecondBlockerZone = 32.0;
constexpr int kTeammateMaxAge = 20;
// Weights that tilt the self-rated behaviors towards the play's purpose.
constexpr double kPlayBias = 1.2;
// Who goes for the ball besides the fastest team-mate: in RECLAIM_BALL a
// presser within kPresserCycles of him; in any play a contender within
// kContenderCycles of him who gets there before every opponent. Each robot
// names the fastest from its own estimates, and they disagree: the receiver
// of a pass the passer had raced as safe (4 or more cycles before every
// opponent) often named the passer or another team-mate and went on
// marking or to his home, and a third of such passes were intercepted
// (issue 15).
constexpr int kPresserCycles = 3;
constexpr int kContenderCycles = 2;
// Our goal kick and the goalie's free kick go long, to a wide team-mate's
// home at least this wide, arriving at this speed, with this utility: above
// any pass to a team-mate who is not the preferred handler (at most 0.8), so
// a short pass out of our box — into the forwards an opponent keeps at its
// edge — is played only when the long kick cannot get there (0.7×).
constexpr double kLongKickMinWidth = 15.0;
constexpr double kLongKickEndSpeed = 0.5;
constexpr double kLongKickUtility = 0.85;
// In their set plays in our half the wall and the markers go to their
// spots (SetPlayDefence) above moving home and within this of the spot.
constexpr double kSetPlayGuardUtility = 0.8;
constexpr double kSetPlayGuardTolerance = 0.5;

// With the ball ours the formation's forwards (base x ≥ kForwardBaseX) run
// ahead of it, up to the offside line, and its midfielders (base x ≥
// kMidfieldBaseX) come up close behind it: the formation's 0.5·ball.x shift
// alone left the forwards level with or behind a ball at x > 10, with no
// forward pass to play (HAMR never got the ball beyond x = 25 against HELIOS
// base, issue 15).
constexpr double kForwardBaseX = -5.0;
constexpr double kMidfieldBaseX = -25.0;
constexpr double kForwardLead = 10.0;
constexpr double kMidfieldBehind = 6.0;

// The attacking x of a home: `shifted` (the formation's), pushed up by the
// role its `base_x` gives, never beyond offside_line − 1.
double attacking_x(double base_x, double shifted, double ball_x, double offside_line) {
  double wanted = shifted;
  if (base_x >= kForwardBaseX) {
    wanted = ball_x + kForwardLead;
  } else if (base_x >= kMidfieldBaseX) {
    wanted = ball_x - kMidfieldBehind;
  }
  return std::max(shifted, std::min(wanted, offside_line - 1.0));
}

const std::set<std::string, std::less<>>& movement_names() {
  static const std::set<std::string, std::less<>> kNames = {
      "go_to",           "go_to_ball", "move_to_pos", "move_to_pos_along_line", "intercept",
      "mark",            "task_mark",  "defend_goal_line", "search_ball", "block_ball_holder"};
  return kNames;
}

}  // namespace

Sequencer::Sequencer(beh::BodyModel model)
    : model_(std::move(model)),
      go_to_(set_.emplace<beh::GoTo>("go_to", model_, 0.5, 1.0)),
      go_to_ball_(set_.emplace<beh::GoTo>("go_to_ball", model_, 0.9, 0.5)),
      move_to_pos_(set_.emplace<beh::MoveToPos>("move_to_pos", model_)),
      along_line_(set_.emplace<beh::MoveToPosAlongLine>("move_to_pos_along_line", model_)),
      teleport_(set_.emplace<beh::TeleportToPos>("teleport_to_pos", model_)),
      search_ball_(set_.emplace<beh::SearchBall>("search_ball", model_)),
      turn_neck_(set_.emplace<beh::TurnNeckToObject>("turn_neck_to_object", model_)),
      choose_view_(set_.emplace<beh::ChooseViewWidth>("choose_view_width", model_)),
      scan_field_(set_.emplace<beh::ScanField>("scan_field", model_)),
      align_neck_(set_.emplace<beh::AlignNeckWithBody>("align_neck_with_body", model_)),
      intercept_(set_.emplace<beh::Intercept>("intercept", model_)),
      intercept_close_(set_.emplace<beh::InterceptClose>("intercept_close", model_)),
      shoot_(set_.emplace<beh::KickTo>("kick_to", model_)),
      close_to_body_(set_.emplace<beh::KickBallCloseToBody>("kick_ball_close_to_body", model_)),
      turn_with_ball_(set_.emplace<beh::TurnWithBallTo>("turn_with_ball_to", model_)),
      hold_ball_(set_.emplace<beh::HoldBall>("hold_ball", model_)),
      freeze_ball_(set_.emplace<beh::FreezeBall>("freeze_ball", model_)),
      dribble_(set_.emplace<beh::Dribble>("dribble", model_)),
      direct_pass_(set_.emplace<beh::DirectPass>("direct_pass", model_)),
      leading_pass_(set_.emplace<beh::LeadingPass>("leading_pass", model_)),
      through_pass_(set_.emplace<beh::ThroughPass>("through_pass", model_)),
      outplay_(set_.emplace<beh::OutplayOpponent>("outplay_opponent", model_)),
      clear_ball_(set_.emplace<beh::ClearBall>("clear_ball", model_)),
      mark_(set_.emplace<beh::Mark>("mark", model_)),
      task_mark_(set_.emplace<beh::Mark>("task_mark", model_)),
      defend_goal_line_(set_.emplace<beh::DefendGoalLine>("defend_goal_line", model_)),
      intercept_shot_(set_.emplace<beh::InterceptScoringAttempt>("intercept_scoring_attempt", model_)),
      catch_ball_(set_.emplace<beh::CatchBall>("catch_ball", model_)),
      tackle_(set_.emplace<beh::Tackle>("tackle", model_)),
      block_(set_.emplace<beh::BlockBallHolder>("block_ball_holder", model_)),
      set_play_guard_(set_.emplace<beh::GoTo>("set_play_guard", model_, kSetPlayGuardUtility,
                                              kSetPlayGuardTolerance)) {
  root_ = &set_.emplace<controller::Composite>(
      "sequencer", std::make_unique<controller::arbiters::UtilityFusion>());
  static_cast<void>(set_.set_root(*root_));
}

void Sequencer::set_play(const Play& play) {
  play_ = play;
  history_.clear();
}

std::optional<ReplanReason> Sequencer::check(const State& state) {
  if (!play_) {
    return ReplanReason::NoPlay;
  }
  if (!fits(play_->type, state)) {
    return ReplanReason::PlayTypeChanged;
  }
  if (play_->update_done(state)) {
    return ReplanReason::PlayDone;
  }
  if (play_->deadline_cycle > 0 && state.cycle > play_->deadline_cycle) {
    return ReplanReason::DeadlinePassed;
  }
  if (stuck()) {
    history_.clear();
    return ReplanReason::Stuck;
  }
  if (looping()) {
    history_.clear();
    return ReplanReason::Looping;
  }
  return std::nullopt;
}

Eigen::Vector2d Sequencer::home(const State& state, int unum) const {
  const auto kind = play_ ? play_->formation : FormationKind::Kickoff;
  const Eigen::Vector2d ball = state.ball.known() ? state.ball.position : Eigen::Vector2d::Zero();
  Eigen::Vector2d at = Formation::of(kind).home(unum, ball, beh::offside_line(state));
  if (play_ && play_->type == PlayType::Trap && unum >= 2 && unum <= 5) {
    at.x() = std::min(at.x() + kTrapStepUp, std::max(ball.x(), at.x()));
  }
  if (play_ && (play_->type == PlayType::Drive || play_->type == PlayType::Scoring)) {
    at.x() = attacking_x(Formation::of(kind).base(unum).x(), at.x(), ball.x(),
                         beh::offside_line(state));
  }
  return at;
}

void Sequencer::add(controller::Behavior& behavior, double weight) {
  // Every behavior is added at most once per cycle and none contains the
  // root, so add() cannot fail here.
  static_cast<void>(root_->add(behavior, weight));
}

int Sequencer::taker(const State& state) const {
  if (play_ && play_->preferred_handler != 0) {
    return play_->preferred_handler;
  }
  if (state.high_level.fastest_teammate != 0) {
    return state.high_level.fastest_teammate;
  }
  return state.self_unum;
}

int Sequencer::long_kick_receiver(const State& state) const {
  const double side = state.ball.position.y() < 0.0 ? -1.0 : 1.0;
  int receiver = 0;
  double furthest = 0.0;
  for (int unum = 2; unum <= Formation::kPlayers; ++unum) {
    const Eigen::Vector2d at = home(state, unum);
    if (at.y() * side >= kLongKickMinWidth && (receiver == 0 || at.x() > furthest)) {
      receiver = unum;
      furthest = at.x();
    }
  }
  return receiver;
}

Eigen::Vector2d Sequencer::clear_of_ball(const State& state, const Eigen::Vector2d& at) const {
  const Eigen::Vector2d away = at - state.ball.position;
  if (!state.ball.known() || away.norm() >= kSetPlayClearance) {
    return at;
  }
  const Eigen::Vector2d direction =
      away.norm() > 1e-6 ? Eigen::Vector2d(away.normalized()) : Eigen::Vector2d(-1.0, 0.0);
  return state.ball.position + direction * kSetPlayClearance;
}

void Sequencer::add_with_ball(const State& state, bool set_play) {
  const PlayType type = play_ ? play_->type : PlayType::Drive;
  const double scoring = type == PlayType::Scoring ? kPlayBias : 1.0;
  const double driving = type == PlayType::Drive ? kPlayBias : 1.0;
  const int preferred = play_ ? play_->preferred_handler : 0;
  for (beh::Pass* pass : {static_cast<beh::Pass*>(&direct_pass_),
                          static_cast<beh::Pass*>(&leading_pass_),
                          static_cast<beh::Pass*>(&through_pass_)}) {
    pass->set_preferred(preferred == state.self_unum ? 0 : preferred);
  }
  if (task_ && task_->kind == coordinator::TaskKind::PassTo) {
    direct_pass_.set_preferred(task_->params.unum);
  }
  add(shoot_, scoring);
  add(direct_pass_);
  add(leading_pass_, driving);
  add(through_pass_, scoring);
  add(clear_ball_);
  if (set_play) {
    return;
  }
  add(dribble_, driving);
  add(outplay_, driving);
  add(close_to_body_);
  add(freeze_ball_);
  add(hold_ball_);
  if (std::fabs(state.self_body_deg) > 90.0) {
    turn_with_ball_.set_direction(0.0);
    add(turn_with_ball_);
  }
}

void Sequencer::add_goalie(const State& state) {
  add(catch_ball_);
  add(intercept_shot_);
  add(defend_goal_line_);
  if (state.ball.known() && rcss::geometry::in_penalty_area(rcss::Side::Left, state.ball.position) &&
      !took_set_play_kick(state)) {
    add(intercept_close_);
    // Out of its goal only for a ball it gets first: a goalie that runs at
    // a ball an opponent plays sooner leaves the goal to his shot.
    const bool fastest = state.high_level.fastest_teammate == state.self_unum ||
                         state.high_level.fastest_teammate == 0;
    if (fastest && state.high_level.self_cycles < state.high_level.opponent_cycles) {
      add(intercept_);
    }
  }
}

void Sequencer::add_set_play(const State& state, PlayType type) {
  const bool ours = type == PlayType::KickoffUs || type == PlayType::CornerKickUs ||
                    type == PlayType::PenaltyUs || type == PlayType::GoalKickUs ||
                    type == PlayType::FreekickUs;
  if (ours && taker(state) == state.self_unum) {
    if (may_kick(state)) {
      if (state.self_goalie) {
        add(hold_ball_);
      }
      const bool long_kick =
          type == PlayType::GoalKickUs || (type == PlayType::FreekickUs && state.self_goalie);
      if (const int receiver = long_kick ? long_kick_receiver(state) : 0; receiver != 0) {
        shoot_.set_target(home(state, receiver), kLongKickEndSpeed, kLongKickUtility);
      }
      add_with_ball(state, true);
    } else if (state.ball.known() && !took_set_play_kick(state)) {
      go_to_ball_.set_target(state.ball.position);
      add(go_to_ball_);
    } else {
      move_to_pos_.set_home(home(state, state.self_unum));
      add(move_to_pos_);
    }
    return;
  }
  if (state.self_goalie) {
    add(defend_goal_line_);
    if (type == PlayType::PenaltyThem) {
      add(catch_ball_);
      add(intercept_shot_);
    }
    return;
  }
  if (!ours && state.ball.known() && state.ball.position.x() < 0.0 &&
      (type == PlayType::FreekickThem || type == PlayType::CornerKickThem)) {
    add_set_play_defence(state);
    return;
  }
  const Eigen::Vector2d at = home(state, state.self_unum);
  move_to_pos_.set_home(ours ? at : clear_of_ball(state, at));
  add(move_to_pos_);
  if (!ours) {
    add(mark_);
  }
}

void Sequencer::add_set_play_defence(const State& state) {
  std::array<Eigen::Vector2d, Formation::kPlayers> homes;
  for (int unum = 1; unum <= Formation::kPlayers; ++unum) {
    homes[static_cast<std::size_t>(unum - 1)] = clear_of_ball(state, home(state, unum));
  }
  const SetPlayDuty duty =
      SetPlayDefence::assign(state, homes)[static_cast<std::size_t>(state.self_unum - 1)];
  if (duty.kind == SetPlayDuty::Kind::Home) {
    move_to_pos_.set_home(duty.spot);
    add(move_to_pos_);
    return;
  }
  // At the wall or marking spot the guard declines and the robot stays.
  set_play_guard_.set_target(duty.spot);
  add(set_play_guard_);
}

BehaviorSetKind Sequencer::open_play_set(const State& state) const {
  const PlayType type = play_ ? play_->type : PlayType::ReclaimBall;
  if (may_kick(state)) {
    return BehaviorSetKind::Attack;
  }
  if (chases(state, type)) {
    return BehaviorSetKind::Chase;
  }
  return state.high_level.possession != Possession::Us ? BehaviorSetKind::Mark : BehaviorSetKind::Support;
}

void Sequencer::impose_set(BehaviorSetKind kind, int until_cycle) {
  imposed_ = kind;
  imposed_until_ = until_cycle;
  imposed_over_.reset();
}

bool Sequencer::may_kick(const State& state) const {
  return model_.kickable(state) && state.self_may_touch_ball;
}

bool Sequencer::took_set_play_kick(const State& state) {
  return state.set_play_taker == state.self_unum;
}

bool Sequencer::chases(const State& state, PlayType type) {
  const auto& hl = state.high_level;
  if (took_set_play_kick(state)) {
    return false;
  }
  const bool fastest = hl.fastest_teammate == 0 || hl.fastest_teammate == state.self_unum ||
                       hl.self_cycles <= hl.teammate_cycles;
  const bool presser =
      type == PlayType::ReclaimBall && hl.self_cycles <= hl.teammate_cycles + kPresserCycles;
  const bool contender = hl.self_cycles <= hl.teammate_cycles + kContenderCycles &&
                         hl.self_cycles < hl.opponent_cycles;
  return fastest || presser || contender;
}

bool Sequencer::marks_in_zone(const State& state) const {
  const auto marked = state.opponent(mark_.opponent());
  if (!marked || !marked->known()) {
    return true;
  }
  return (marked->position - home(state, state.self_unum)).norm() <= kMarkZone;
}

bool Sequencer::second_blocker(const State& state) const {
  if (!state.ball.known() || (state.ball.position - beh::our_goal()).norm() > kSecondBlockerZone ||
      block_.holder(state) == 0) {
    return false;
  }
  const double mine = (state.self().position - state.ball.position).norm();
  int nearer = 0;
  for (int unum = 2; unum <= Formation::kPlayers; ++unum) {
    const auto& mate = state.teammates[static_cast<std::size_t>(unum - 1)];
    if (unum != state.self_unum && mate.known() && state.cycle - mate.seen_cycle <= kTeammateMaxAge &&
        (mate.position - state.ball.position).norm() < mine) {
      ++nearer;
    }
  }
  return nearer <= 1;
}

void Sequencer::add_imposed(const State& state, BehaviorSetKind kind) {
  switch (kind) {
    case BehaviorSetKind::Attack:
      if (may_kick(state)) {
        add_with_ball(state, false);
      }
      break;
    case BehaviorSetKind::Chase:
      add(intercept_close_);
      add(intercept_);
      add(block_);
      break;
    case BehaviorSetKind::Mark:
      add(tackle_);
      add(mark_);
      add(intercept_shot_);
      break;
    case BehaviorSetKind::Cover:
      add(intercept_shot_);
      if (state.ball.known()) {
        along_line_.set_line(beh::our_goal(), state.ball.position,
                             std::max(5.0, home(state, state.self_unum).x() - beh::our_goal().x()));
        add(along_line_);
      }
      break;
    case BehaviorSetKind::Support:
    case BehaviorSetKind::Kickoff:
    case BehaviorSetKind::Stoppage:
    case BehaviorSetKind::SetPlay:
    case BehaviorSetKind::Goalie:
      break;
  }
  move_to_pos_.set_home(home(state, state.self_unum));
  add(move_to_pos_);
}

void Sequencer::add_open_play(const State& state) {
  const PlayType type = play_ ? play_->type : PlayType::ReclaimBall;
  const auto& hl = state.high_level;
  if (state.self_goalie) {
    active_set_ = BehaviorSetKind::Goalie;
    // A goalie catches what it can and never dribbles in front of its goal.
    if (may_kick(state)) {
      add(catch_ball_);
      add_with_ball(state, true);
    } else {
      add_goalie(state);
    }
    return;
  }
  const BehaviorSetKind natural = open_play_set(state);
  if (imposed_ && state.cycle <= imposed_until_ && imposed_over_.value_or(natural) == natural) {
    imposed_over_ = natural;
    active_set_ = *imposed_;
    add_imposed(state, *imposed_);
    return;
  }
  imposed_.reset();
  active_set_ = natural;
  if (may_kick(state)) {
    add_with_ball(state, false);
    return;
  }
  if (!took_set_play_kick(state)) {
    add(intercept_close_);
  }
  if (chases(state, type)) {
    add(intercept_, type == PlayType::ReclaimBall ? kPlayBias : 1.0);
    add(block_, type == PlayType::ReclaimBall ? kPlayBias : 1.0);
  } else if (second_blocker(state)) {
    add(block_);
  }
  if (hl.possession != Possession::Us) {
    add(tackle_, type == PlayType::ReclaimBall ? kPlayBias : 1.0);
    if (marks_in_zone(state)) {
      add(mark_);
    }
    // The back four hold their line (the formation's back_line_spot as
    // home): each one's cover point on the ball's line to our goal put all
    // four on one spot 6.5 m out (issue 15).
    add(intercept_shot_);
  }
  // A taker who ran into the ball it kicked would touch it too.
  const Eigen::Vector2d at = home(state, state.self_unum);
  move_to_pos_.set_home(took_set_play_kick(state) ? clear_of_ball(state, at) : at);
  add(move_to_pos_);
}

void Sequencer::add_task(const State& state) {
  if (!task_) {
    return;
  }
  const auto& params = task_->params;
  switch (task_->kind) {
    case coordinator::TaskKind::Mark:
      task_mark_.set_opponent(params.unum);
      add(task_mark_, kTaskWeight);
      break;
    case coordinator::TaskKind::Goto:
      go_to_.set_target(params.point);
      add(go_to_, kTaskWeight);
      break;
    case coordinator::TaskKind::Guard:
      if ((state.self().position - params.point).norm() > params.radius) {
        go_to_.set_target(params.point);
        add(go_to_, kTaskWeight);
      }
      break;
    case coordinator::TaskKind::Intercept:
      add(intercept_, kTaskWeight);
      break;
    case coordinator::TaskKind::DefendGoal:
      if (state.ball.known()) {
        along_line_.set_line(beh::our_goal(), state.ball.position, 3.0);
        add(along_line_, kTaskWeight);
      }
      break;
    case coordinator::TaskKind::PassTo:
    case coordinator::TaskKind::Formation:
    case coordinator::TaskKind::Play:
      break;
  }
}

Vote Sequencer::run_play(const State& state) {
  root_->clear();
  // kick_to shoots unless a set play aims it this cycle.
  shoot_.clear_target();
  if (!play_) {
    active_set_.reset();
    return {};
  }
  add(turn_neck_);
  add(scan_field_);
  add(choose_view_);
  add(align_neck_);
  add(search_ball_);
  if (beh::TeleportToPos::move_allowed(state.play_mode)) {
    active_set_ = BehaviorSetKind::Kickoff;
    teleport_.set_position(Formation::of(FormationKind::Kickoff).base(state.self_unum));
    add(teleport_);
  } else if (rcss::ignores_kicks(state.play_mode)) {
    // A stoppage (offside, foul, back pass…): the ball is dead, take up
    // position clear of it for the free kick that follows.
    active_set_ = BehaviorSetKind::Stoppage;
    move_to_pos_.set_home(clear_of_ball(state, home(state, state.self_unum)));
    add(move_to_pos_);
  } else if (const auto set_play = set_play_for(state)) {
    active_set_ = BehaviorSetKind::SetPlay;
    add_set_play(state, *set_play);
  } else {
    add_task(state);
    add_open_play(state);
  }
  Vote vote = set_.gen_action(state);
  aim_head_after_turn(state, vote);
  record(state);
  return vote;
}

void Sequencer::aim_head_after_turn(const State& state, Vote& vote) const {
  const auto* turn =
      vote.action.body ? std::get_if<rcss::commands::Turn>(&*vote.action.body) : nullptr;
  if (turn == nullptr) {
    return;
  }
  const auto& arbitration = root_->last_arbitration();
  if (arbitration.source(controller::Channel::Body) == &search_ball_) {
    vote.action.neck.reset();
    return;
  }
  const controller::Behavior* neck = arbitration.source(controller::Channel::Neck);
  if (neck != nullptr && neck != &turn_neck_) {
    return;
  }
  vote.action.neck = turn_neck_.neck_command(state, model_.turn_angle(state, turn->moment));
}

std::vector<std::string> Sequencer::candidate_names() const {
  std::vector<std::string> names;
  for (const auto& candidate : root_->candidates()) {
    names.push_back(candidate.behavior->name());
  }
  return names;
}

void Sequencer::record(const State& state) {
  const controller::Behavior* winner = root_->last_arbitration().source(controller::Channel::Body);
  Step step;
  step.cycle = state.cycle;
  step.position = state.self().position;
  step.winner = winner != nullptr ? winner->name() : "";
  step.movement = state.play_mode == rcss::PlayMode::PlayOn &&
                  movement_names().contains(step.winner);
  history_.push_back(std::move(step));
  while (history_.size() > static_cast<std::size_t>(std::max(kStuckCycles, kLoopCycles))) {
    history_.pop_front();
  }
}

bool Sequencer::stuck() const {
  if (history_.size() < static_cast<std::size_t>(kStuckCycles)) {
    return false;
  }
  const Step& first = history_.front();
  for (const Step& step : history_) {
    if (!step.movement || step.winner != first.winner) {
      return false;
    }
  }
  return (history_.back().position - first.position).norm() < kStuckDistance;
}

bool Sequencer::looping() const {
  if (history_.size() < static_cast<std::size_t>(kLoopCycles)) {
    return false;
  }
  const auto begin = history_.end() - kLoopCycles;
  const std::string& a = begin->winner;
  const std::string& b = (begin + 1)->winner;
  if (a == b || a.empty() || b.empty()) {
    return false;
  }
  for (auto it = begin; it != history_.end(); ++it) {
    const auto index = it - begin;
    if (!it->movement || it->winner != (index % 2 == 0 ? a : b)) {
      return false;
    }
  }
  return true;
}

}  // namespace hamr::agent::sequencer
