#pragma once

#include "agent/controller/state.hpp"
#include "agent/sequencer/formation.hpp"
#include "agent/sequencer/play_type.hpp"

namespace hamr::agent::sequencer {

// What the Deliberator hands the Sequencer (thesis §4.2.2): the formation,
// the play type, the preferred ball handler, and when the play began and
// must be over. The play itself knows when it is done (update_done). A plain
// value.
struct Play {
  FormationKind formation = FormationKind::Kickoff;
  PlayType type = PlayType::KickoffUs;
  // The team-mate who should take the ball (set plays: the taker); 0 = none.
  int preferred_handler = 0;
  int start_cycle = 0;
  // The cycle after which the play has expired; 0 = no deadline.
  int deadline_cycle = 0;
  bool done = false;

  // Sets `done` when the play has reached its end in `state`: ReclaimBall
  // and Trap once we have the ball; Drive once they have it or the ball is
  // past x = 20 (time to score); Scoring once they have it or the ball is
  // back behind x = 10; a set play once the play mode is play_on again (or
  // another set play began). Returns `done`; once done, stays done.
  bool update_done(const controller::State& state);
};

}  // namespace hamr::agent::sequencer
