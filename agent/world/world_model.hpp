#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "agent/world/high_level_world_model.hpp"
#include "agent/world/localizer.hpp"
#include "agent/world/world_state.hpp"
#include "rcss/commands/player_command.hpp"
#include "rcss/params/player_params.hpp"
#include "rcss/params/player_type.hpp"
#include "rcss/params/server_params.hpp"
#include "rcss/play_mode.hpp"
#include "rcss/sensors/server_message.hpp"
#include "rcss/side.hpp"

namespace hamr::agent::world {

// Tuning of the world model that is ours, not the server's.
struct WorldModelConfig {
  // Confidence is multiplied by this for every simulation step an object
  // goes unseen (0.95: about 0.6 after 10 cycles, 0.36 after 20).
  double confidence_decay = 0.95;
  // A player seen without a number is matched to the nearest estimate of
  // its team (or of either team, without a team) within this distance plus
  // player_speed_max per cycle since that estimate was seen.
  double match_distance = 2.0;
  // Estimates older than this many cycles are not matched to any more.
  int match_max_age = 30;
};

// The robot's world model (thesis' State layer, the WM): it consumes the
// server messages one by one — init, parameters, player types, sense_body,
// see, referee hear, type changes, score — plus the commands the robot sent
// (for the motion model between sees) and facts team-mates told us (through
// the Coordinator), and keeps one estimate of ourselves, the ball and the 22
// players in our own team frame (we attack +x whichever side we play).
// state() exports it, with the high-level facts, as a WorldState.
//
// Timing: every sense_body is one simulation step (the clock stands still
// during before_kick_off and stoppages, the world does not), so prediction
// and confidence decay run once per sense_body; see and hear of the same
// step refine that prediction. Physics constants come only from the
// parameter messages (defaults until they arrive).
//
// Owns all its state; not thread-safe (one robot thread updates and reads).
class WorldModel {
 public:
  // A model for a robot of team `team_name` (needed to tell team-mates from
  // opponents in see), `goalie` if it connected as the goalie.
  explicit WorldModel(std::string team_name, bool goalie = false, WorldModelConfig config = {});

  // Feeds one message from the server. Messages the world model does not
  // use (ok, error, warning, think, fullstate…) are ignored; a parameter
  // message with a malformed value is ignored as a whole.
  void update(const rcss::sensors::ServerMessage& message);

  // The robot sent `command` this cycle (after the last sense_body): turn,
  // turn_neck, kick, move and change_view feed the prediction of the next
  // step — each only if the next sense_body's counter shows the server
  // executed it (a command lost or late in real-time mode is not
  // predicted). Other commands are ignored.
  void on_command_sent(const rcss::commands::PlayerCommand& command);

  // A team-mate told us where the ball was at `cycle` (team frame). Kept,
  // and predicted forward to now, only if newer than our own sighting.
  // Returns whether it was kept.
  bool receive_ball(int cycle, const Eigen::Vector2d& position, const Eigen::Vector2d& velocity);
  // A team-mate told us where player `unum` of our team (`teammate`) or
  // theirs was at `cycle`. Kept only if newer than local sensing; our own
  // estimate is never overwritten. Returns whether it was kept.
  bool receive_player(bool teammate, int unum, int cycle, const Eigen::Vector2d& position);

  // The model as a WorldState value, high-level facts included.
  [[nodiscard]] WorldState state() const;

  [[nodiscard]] const rcss::params::ServerParams& server_params() const { return server_; }
  [[nodiscard]] const rcss::params::PlayerParams& player_params() const { return player_params_; }
  // The player types received so far; index = type id, type 0 always exists.
  [[nodiscard]] const std::vector<rcss::params::PlayerType>& player_types() const {
    return types_;
  }
  // Our own type (type 0 until a change_player_type names ours).
  [[nodiscard]] const rcss::params::PlayerType& self_type() const;
  [[nodiscard]] rcss::Side side() const { return side_; }
  [[nodiscard]] int unum() const { return unum_; }
  // Sets the uniform number before a reconnect, whose reply does not carry
  // it; numbers outside 1..11 are ignored.
  void set_unum(int unum);
  // Server time of the newest sense_body or see.
  [[nodiscard]] int time() const { return time_; }
  // Simulation steps seen (sense_body messages), also while the clock stands.
  [[nodiscard]] long steps() const { return steps_; }
  [[nodiscard]] rcss::PlayMode play_mode() const { return play_mode_; }
  // The newest sense_body, if any.
  [[nodiscard]] const std::optional<rcss::sensors::SenseBody>& last_sense_body() const {
    return last_body_;
  }
  // The fix of the newest see, if it had landmarks.
  [[nodiscard]] const std::optional<Localizer::Fix>& last_fix() const { return last_fix_; }

 private:
  struct Track {
    Eigen::Vector2d position{0.0, 0.0};
    Eigen::Vector2d velocity{0.0, 0.0};
    std::optional<double> body;  // radians, team frame
    int seen_time = -1;          // server time
    long seen_step = -1;         // step counter
    long seen_see = -1;          // see counter: matched once per see
    bool goalie = false;
    int type = 0;
    double stamina = 0.0;
    // The newest see showed it kicking in the cycle before (`k`) or
    // starting a tackle (`t`, not shown the see before).
    bool kicked = false;
    bool tackling = false;
  };

  void on_init(rcss::Side side, int unum, std::optional<rcss::PlayMode> mode);
  void on_sense_body(const rcss::sensors::SenseBody& body);
  void on_see(const rcss::sensors::See& see);
  void on_hear(const rcss::sensors::Hear& hear);
  void on_type_change(const rcss::sensors::ChangePlayerType& change);
  void on_referee(const std::string& message);
  // At the start of a step (its sense_body `body`), the ball touches of the
  // step that ended: our own kick or tackle (the server's counters), the
  // kicks and tackles that step's see showed near the ball it saw, and for
  // the set play's taker also any other player it put within his kickable
  // area of the ball. They keep set_play_taker_ and the last kickers.
  void note_touches(const rcss::sensors::SenseBody& body);
  // The ball at rest on the centre spot, as of now.
  void place_ball_for_kick_off();

  void predict_self(const rcss::sensors::SenseBody& body);
  void predict_ball();
  void see_ball(const rcss::sensors::SeenObject& seen, double head);
  void see_player(const rcss::sensors::SeenObject& seen, double head);
  Track* match_track(std::optional<bool> ours, const Eigen::Vector2d& position);
  bool move_allowed() const;
  double confidence(long seen_step) const;
  PlayerEstimate export_track(const Track& track) const;
  const rcss::params::PlayerType& type(int id) const;

  std::string team_name_;
  bool goalie_;
  WorldModelConfig config_;
  rcss::params::ServerParams server_;
  rcss::params::PlayerParams player_params_;
  std::vector<rcss::params::PlayerType> types_;
  // HighLevelWorldModel::dash_models(server_, types_), redone whenever either
  // changes, so that state()'s analysis does not redo them every cycle.
  std::vector<HighLevelWorldModel::DashModel> dash_models_;

  rcss::Side side_ = rcss::Side::Left;
  int unum_ = 1;
  rcss::PlayMode play_mode_ = rcss::PlayMode::BeforeKickOff;
  int our_score_ = 0;
  int their_score_ = 0;
  int time_ = 0;
  long steps_ = 0;
  long sees_ = 0;

  // Ourselves, team frame, radians.
  Eigen::Vector2d position_{0.0, 0.0};
  Eigen::Vector2d velocity_{0.0, 0.0};
  double body_ = 0.0;
  double neck_ = 0.0;
  double stamina_ = 8000.0;
  double effort_ = 1.0;
  double capacity_ = 130600.0;
  rcss::commands::ViewWidth view_width_ = rcss::commands::ViewWidth::Normal;
  rcss::commands::ViewQuality view_quality_ = rcss::commands::ViewQuality::High;
  long self_seen_step_ = -1;
  // A see has fixed our head. Until then the head is only its start value
  // (0, which the server's start body makes 180° wrong for the right team)
  // and must not anchor a fix, even once a move has placed us.
  bool head_fixed_ = false;
  std::optional<Localizer::Fix> last_fix_;
  bool sensed_body_ = false;
  std::optional<rcss::sensors::SenseBody> last_body_;

  // Commands sent since the last sense_body.
  std::optional<double> pending_turn_;  // degrees
  std::optional<double> pending_neck_;  // degrees
  std::optional<Eigen::Vector2d> pending_move_;
  std::optional<rcss::commands::Kick> pending_kick_;

  Track ball_;
  // The newest ball position seen (not predicted), for velocity by
  // difference.
  Eigen::Vector2d ball_observed_{0.0, 0.0};
  long ball_observed_step_ = -1;
  // A see showed no ball where we expected one: confidence 0 until seen or
  // told again.
  bool ball_lost_ = false;
  std::array<Track, 11> teammates_{};
  std::array<Track, 11> opponents_{};

  // Who touched the ball, for the set-play rules (WorldState's
  // set_play_taker, self_may_touch_ball, catch_is_back_pass).
  struct Kicker {
    bool ours = false;
    int unum = 0;
  };
  void note_kicker(Kicker kicker);
  // Our kick sent this cycle was sent in one of our set plays.
  bool kick_sent_in_set_play_ = false;
  int set_play_taker_ = 0;
  // Our dash counter when we took the set play's kick.
  int taker_dashes_ = 0;
  long taker_since_step_ = -1;
  // The last two different kickers (CatchRef's back passers); an opponent's
  // touch forgets the one before.
  std::optional<Kicker> last_kicker_;
  std::optional<Kicker> before_last_kicker_;
  std::vector<Track> unknown_teammates_;
  std::vector<Track> unknown_opponents_;
};

}  // namespace hamr::agent::world
