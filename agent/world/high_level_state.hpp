#pragma once

#include <string_view>

#include <Eigen/Core>

namespace hamr::agent::world {

// Which team controls the ball: the one whose fastest player reaches it
// first (or already has it kickable).
enum class Possession { Nobody, Us, Them };

// The play mode seen from our side: set plays and restarts resolved to "us"
// (we take it) or "them". Infringements (offside, fouls, back pass, catch and
// free-kick faults, illegal defense) map to the free kick that follows them
// for the other side; drop_ball is PlayOn (the referee resumes at once).
enum class PlaySituation {
  BeforeKickOff,
  PlayOn,
  KickOffUs,
  KickOffThem,
  KickInUs,
  KickInThem,
  CornerKickUs,
  CornerKickThem,
  GoalKickUs,
  GoalKickThem,
  FreeKickUs,
  FreeKickThem,
  PenaltyUs,
  PenaltyThem,
  GoalUs,    // we scored; kick-off for them follows
  GoalThem,  // they scored; kick-off for us follows
  TimeOver,
};

// "kick_off_us", "free_kick_them", "play_on"…: stable names for telemetry.
std::string_view to_string(PlaySituation situation);

// What the high-level world model concludes each cycle (DESIGN.md, State
// layer): possession, offside lines, the deepest attacker, who is fastest to
// the ball and the play situation. Positions and lines are in the robot's
// own team frame (we attack +x). A plain value.
struct HighLevelState {
  // Cycles counts at or above this mean "cannot reach the ball within the
  // horizon the model looks ahead".
  static constexpr int kUnreachable = 100;

  Possession possession = Possession::Nobody;
  PlaySituation situation = PlaySituation::BeforeKickOff;
  // x our attackers must not pass: max(second-last opponent x, ball x, 0).
  double offside_line = 0.0;
  // x the opponents' attackers must not pass, the mirror image of the above
  // on our side: min(our second-last player x, ball x, 0).
  double defense_line = 0.0;
  // The known opponent nearest to our goal line (smallest x), not their
  // goalie; 0 when no opponent is known.
  int deepest_attacker = 0;
  // Team-mate (ourselves included) and opponent who reach the ball first,
  // with the cycles they need; 0 / kUnreachable when none is known. A set
  // play's taker who may not touch the ball again yet
  // (WorldState::set_play_taker) is never the fastest team-mate.
  int fastest_teammate = 0;
  int teammate_cycles = kUnreachable;
  int fastest_opponent = 0;
  int opponent_cycles = kUnreachable;
  // Our own cycles to the ball and the point where we would meet it.
  int self_cycles = kUnreachable;
  Eigen::Vector2d self_intercept{0.0, 0.0};
  // The ball is within our kickable area now.
  bool ball_kickable = false;
};

}  // namespace hamr::agent::world
