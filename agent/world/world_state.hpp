#pragma once

#include <Eigen/Core>

#include "agent/world/high_level_state.hpp"
#include "rcss/commands/view_mode.hpp"
#include "rcss/play_mode.hpp"
#include "rcss/side.hpp"

#include <array>
#include <optional>
#include <vector>

namespace hamr::agent::world {

// What a robot believes about one player. Positions are in the robot's own
// team frame: our goal at x = -52.5 whichever side we play on (global
// coordinates negated for the right team).
struct PlayerEstimate {
  Eigen::Vector2d position{0.0, 0.0};
  // Heterogeneous player type id (0 = the default type).
  int type = 0;
  // Current stamina; meaningful for team-mates (ours from sense_body, others
  // as last told), left at the default for opponents.
  double stamina = 0.0;
  // Cycle of the newest information; -1 when nothing is known.
  int seen_cycle = -1;
  // Velocity (m/cycle) in the team frame, from the see's distance/direction
  // changes or from successive sightings; zero when unknown.
  Eigen::Vector2d velocity{0.0, 0.0};
  // Body direction in degrees in the team frame, when it was seen.
  std::optional<double> body_deg;
  bool goalie = false;
  // 1 when seen this cycle, decaying towards 0 with every cycle unseen.
  double confidence = 0.0;

  [[nodiscard]] bool known() const { return seen_cycle >= 0; }
};

// What a robot believes about the ball, in the same frame.
struct BallEstimate {
  Eigen::Vector2d position{0.0, 0.0};
  Eigen::Vector2d velocity{0.0, 0.0};
  int seen_cycle = -1;
  // 1 when seen this cycle, decaying towards 0 with every cycle unseen.
  double confidence = 0.0;

  [[nodiscard]] bool known() const { return seen_cycle >= 0; }
};

// Our executed-command counters as the last sense_body reported them
// (cumulative; -1 for counters the protocol version does not send).
struct CommandCounters {
  int kick = 0;
  int dash = 0;
  int turn = 0;
  int say = 0;
  int turn_neck = -1;
  int catch_ = -1;
  int move = -1;
  int change_view = -1;
};

// The view of the world that the Controller's behaviors, the Sequencer and
// the Coordinator's utilities read: positions, types, stamina, ball, cycle,
// our own body, the play mode and the high-level facts. WorldModel fills
// one of these each cycle (WorldModel::state()). A plain value: copyable, no
// ownership, not synchronised.
struct WorldState {
  static constexpr int kTeamSize = 11;

  int cycle = 0;
  // Our own uniform number, 1..11.
  int self_unum = 1;
  double stamina_max = 8000.0;
  // Indexed by unum - 1; teammates[self_unum - 1] is ourselves.
  std::array<PlayerEstimate, kTeamSize> teammates{};
  std::array<PlayerEstimate, kTeamSize> opponents{};
  BallEstimate ball{};

  // Own body and match facts the Controller's behaviors and the Sequencer
  // read (added by agent-play; the world model fills them each cycle).
  // Body direction in degrees in the team frame, 0 = towards the opponents'
  // goal (+x), as the server measures angles.
  double self_body_deg = 0.0;
  // Neck angle relative to the body, degrees.
  double self_neck_deg = 0.0;
  Eigen::Vector2d self_velocity{0.0, 0.0};
  // True when this robot plays as our goalie.
  bool self_goalie = false;
  // The side we play on; the play mode's L/R suffix is resolved with it.
  rcss::Side side = rcss::Side::Left;
  rcss::PlayMode play_mode = rcss::PlayMode::BeforeKickOff;

  // Own body state from sense_body and self-localisation (agent-world).
  double self_effort = 1.0;
  double self_stamina_capacity = 130600.0;
  // Confidence in our own position: 1 right after a see with landmarks.
  double self_confidence = 0.0;
  rcss::commands::ViewWidth view_width = rcss::commands::ViewWidth::Normal;
  rcss::commands::ViewQuality view_quality = rcss::commands::ViewQuality::High;
  // Distance between our centre and the ball's at which we can kick.
  double kickable_area = 1.085;
  int our_score = 0;
  int their_score = 0;
  CommandCounters counters{};
  // Cycles our tackle still blocks body commands (sense_body tackle expires).
  int tackle_expires = 0;
  // We collided with the ball, a player or a post in the last step.
  bool collided = false;
  // The set-play rules that hang on who touched the ball (rcssserver's
  // FreeKickRef and CatchRef), as this robot's world model tells them
  // (WorldModel): the team-mate (ourselves included) who took our set
  // play's kick while no other player has touched the ball since, 0 when
  // none; whether we may touch the ball, false when we are that taker and
  // have dashed since the kick (the touch would be a free-kick fault; more
  // kicks without a dash are one compound kick); and whether a catch by our
  // goalie now would be a back pass (a team-mate kicked the ball last).
  int set_play_taker = 0;
  bool self_may_touch_ball = true;
  bool catch_is_back_pass = false;
  // Players seen without a number and not matched to a numbered estimate.
  std::vector<PlayerEstimate> unknown_teammates;
  std::vector<PlayerEstimate> unknown_opponents;
  // The high-level world model's conclusions for this cycle.
  HighLevelState high_level{};

  // The estimate of team-mate or opponent `unum`, or nullopt when `unum` is
  // not in 1..11.
  [[nodiscard]] std::optional<PlayerEstimate> teammate(int unum) const;
  [[nodiscard]] std::optional<PlayerEstimate> opponent(int unum) const;
  // Our own estimate (self_unum must be in 1..11).
  [[nodiscard]] const PlayerEstimate& self() const;
};

}  // namespace hamr::agent::world
