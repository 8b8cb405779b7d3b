#include "agent/world/world_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>

#include "agent/world/high_level_world_model.hpp"
#include "rcss/geometry/angles.hpp"

namespace hamr::agent::world {

namespace {

using rcss::geometry::angle_of;
using rcss::geometry::deg_to_rad;
using rcss::geometry::normalize_rad;
using rcss::geometry::polar;
using rcss::geometry::rad_to_deg;

// Sightings of the ball this many steps apart or closer give a velocity by
// difference when the see carried no distance/direction change.
constexpr long kDifferenceSteps = 3;
// A player that collided with the ball or another player leaves the step
// with its velocity multiplied by this (spec §5.9; fixed in rcssserver, not
// a parameter).
constexpr double kCollisionVelocityFactor = -0.1;

bool valid_unum(int unum) { return unum >= 1 && unum <= WorldState::kTeamSize; }

// A set play's taker is let off its ban this many steps (30 s) after its
// kick even if no touch by another player was seen (one may have gone
// unseen; the referee itself never lets it off).
constexpr long kSetPlayTakerSteps = 300;

// Modes in which our team takes a set play's kick (FreeKickRef's kick
// taker): kick-offs, kick-ins, corners, goal kicks, free kicks.
bool our_set_play(rcss::PlayMode mode, rcss::Side side) {
  using S = PlaySituation;
  switch (HighLevelWorldModel::situation(mode, side)) {
    case S::KickOffUs:
    case S::KickInUs:
    case S::CornerKickUs:
    case S::GoalKickUs:
    case S::FreeKickUs:
      return true;
    default:
      return false;
  }
}

// No object a player sees is farther than this.
constexpr double kMaxSeenDistance = 200.0;
// A ball we expected this far inside the view cone's edge but did not see
// is lost. Our estimate of an unseen ball drifts by metres (10 degrees at
// 20 m), and a lost ball costs a search, so near the edge it is kept: an
// unseen ball there is more likely just outside.
constexpr double kLostBallConeMarginDeg = 15.0;

// A see entry with a usable distance and direction (finite, in range).
bool placeable(const rcss::sensors::SeenObject& seen) {
  return seen.distance && seen.direction && *seen.distance >= 0.0 &&
         *seen.distance <= kMaxSeenDistance && std::isfinite(*seen.direction);
}

// Distance/direction changes and body directions that are finite.
bool finite(const std::optional<double>& value) { return value && std::isfinite(*value); }

// The velocity an object seen at `relative` (from us) with the see's
// distance and direction changes has, given our own velocity: the radial
// part is DISTCHG, the tangential part DIRCHG (deg/cycle) times distance.
Eigen::Vector2d velocity_from_changes(const Eigen::Vector2d& relative, double dist_change,
                                      double dir_change, const Eigen::Vector2d& own_velocity) {
  const double distance = relative.norm();
  if (distance < 1e-9) {
    return own_velocity;
  }
  const Eigen::Vector2d e = relative / distance;
  const Eigen::Vector2d normal(-e.y(), e.x());
  return own_velocity + e * dist_change + normal * (deg_to_rad(dir_change) * distance);
}

}  // namespace

WorldModel::WorldModel(std::string team_name, bool goalie, WorldModelConfig config)
    : team_name_(std::move(team_name)), goalie_(goalie), config_(config),
      types_{rcss::params::PlayerType::from_defaults(server_)},
      dash_models_(HighLevelWorldModel::dash_models(server_, types_)) {}

const rcss::params::PlayerType& WorldModel::type(int id) const {
  if (id >= 0 && static_cast<std::size_t>(id) < types_.size()) {
    return types_[static_cast<std::size_t>(id)];
  }
  return types_[0];
}

const rcss::params::PlayerType& WorldModel::self_type() const {
  return type(teammates_[static_cast<std::size_t>(unum_ - 1)].type);
}

void WorldModel::update(const rcss::sensors::ServerMessage& message) {
  std::visit(
      [this](const auto& m) {
        using M = std::decay_t<decltype(m)>;
        namespace s = rcss::sensors;
        if constexpr (std::is_same_v<M, s::See>) {
          on_see(m);
        } else if constexpr (std::is_same_v<M, s::SenseBody>) {
          on_sense_body(m);
        } else if constexpr (std::is_same_v<M, s::Hear>) {
          on_hear(m);
        } else if constexpr (std::is_same_v<M, s::PlayerInitReply>) {
          on_init(m.side, m.unum, m.play_mode);
        } else if constexpr (std::is_same_v<M, s::ReconnectReply>) {
          on_init(m.side, unum_, m.play_mode);
        } else if constexpr (std::is_same_v<M, s::ChangePlayerType>) {
          on_type_change(m);
        } else if constexpr (std::is_same_v<M, s::Score>) {
          our_score_ = m.our;
          their_score_ = m.opp;
        } else if constexpr (std::is_same_v<M, s::ServerParamMessage>) {
          if (auto params = rcss::params::ServerParams::from_message(m.value)) {
            server_ = *params;
            types_[0] = rcss::params::PlayerType::from_defaults(server_);
            dash_models_ = HighLevelWorldModel::dash_models(server_, types_);
          }
        } else if constexpr (std::is_same_v<M, s::PlayerParamMessage>) {
          if (auto params = rcss::params::PlayerParams::from_message(m.value)) {
            player_params_ = *params;
          }
        } else if constexpr (std::is_same_v<M, s::PlayerTypeMessage>) {
          if (auto player_type = rcss::params::PlayerType::from_message(m.value);
              player_type && player_type->id >= 0 && player_type->id < 1000) {
            const auto id = static_cast<std::size_t>(player_type->id);
            if (types_.size() <= id) {
              types_.resize(id + 1, types_[0]);
            }
            types_[id] = *player_type;
            dash_models_ = HighLevelWorldModel::dash_models(server_, types_);
          }
        }
      },
      message);
}

void WorldModel::set_unum(int unum) {
  if (valid_unum(unum)) {
    unum_ = unum;
  }
}

void WorldModel::on_init(rcss::Side side, int unum, std::optional<rcss::PlayMode> mode) {
  side_ = side;
  if (valid_unum(unum)) {
    unum_ = unum;
  }
  if (mode) {
    play_mode_ = *mode;
  }
  teammates_[static_cast<std::size_t>(unum_ - 1)].goalie = goalie_;
}

void WorldModel::on_command_sent(const rcss::commands::PlayerCommand& command) {
  namespace c = rcss::commands;
  // The server rejects what is not a number; so does the prediction.
  if (const auto* turn = std::get_if<c::Turn>(&command)) {
    if (std::isfinite(turn->moment)) {
      pending_turn_ = turn->moment;
    }
  } else if (const auto* neck = std::get_if<c::TurnNeck>(&command)) {
    if (std::isfinite(neck->moment)) {
      pending_neck_ = neck->moment;
    }
  } else if (const auto* move = std::get_if<c::Move>(&command)) {
    if (std::isfinite(move->x) && std::isfinite(move->y)) {
      pending_move_ = Eigen::Vector2d(move->x, move->y);
    }
  } else if (const auto* kick = std::get_if<c::Kick>(&command)) {
    if (std::isfinite(kick->power) && std::isfinite(kick->direction)) {
      pending_kick_ = *kick;
      kick_sent_in_set_play_ = our_set_play(play_mode_, side_);
    }
  } else if (const auto* view = std::get_if<c::ChangeView>(&command)) {
    view_width_ = view->width;
    view_quality_ = view->quality.value_or(c::ViewQuality::High);
  }
}

bool WorldModel::move_allowed() const {
  using rcss::PlayMode;
  switch (play_mode_) {
    case PlayMode::BeforeKickOff:
    case PlayMode::GoalL:
    case PlayMode::GoalR:
      return true;
    case PlayMode::FreeKickL:
    case PlayMode::FreeKickR:
      // The goalie may move with the ball it caught.
      return goalie_;
    default:
      return false;
  }
}

void WorldModel::on_sense_body(const rcss::sensors::SenseBody& body) {
  note_touches(body);
  ++steps_;
  time_ = body.time;
  view_width_ = body.view_width;
  view_quality_ = body.view_quality;
  if (std::isfinite(body.stamina) && std::isfinite(body.effort)) {
    stamina_ = body.stamina;
    effort_ = body.effort;
  }
  if (finite(body.stamina_capacity)) {
    capacity_ = *body.stamina_capacity;
  }
  Track& self = teammates_[static_cast<std::size_t>(unum_ - 1)];
  self.stamina = stamina_;

  // Drop the commands the server's counters say it did not execute.
  if (last_body_) {
    const auto executed = [](int now, int before) { return now > before; };
    if (!executed(body.turn_count, last_body_->turn_count)) {
      pending_turn_.reset();
    }
    if (!executed(body.kick_count, last_body_->kick_count)) {
      pending_kick_.reset();
    }
    if (body.turn_neck_count && last_body_->turn_neck_count &&
        !executed(*body.turn_neck_count, *last_body_->turn_neck_count)) {
      pending_neck_.reset();
    }
    if (body.move_count && last_body_->move_count &&
        !executed(*body.move_count, *last_body_->move_count)) {
      pending_move_.reset();
    }
  }

  // Predict the ball first: our kick uses the pose we kicked from.
  predict_ball();
  predict_self(body);
  for (std::array<Track, 11>* team : {&teammates_, &opponents_}) {
    for (std::size_t i = 0; i < team->size(); ++i) {
      Track& track = (*team)[i];
      if (track.seen_time < 0 || (team == &teammates_ && static_cast<int>(i) + 1 == unum_)) {
        continue;
      }
      track.position += track.velocity;
      track.velocity *= type(track.type).player_decay;
    }
  }
  pending_turn_.reset();
  pending_neck_.reset();
  pending_move_.reset();
  pending_kick_.reset();
  sensed_body_ = true;
  last_body_ = body;
}

void WorldModel::note_kicker(Kicker kicker) {
  if (!kicker.ours) {
    last_kicker_ = kicker;
    before_last_kicker_.reset();
    return;
  }
  if (!last_kicker_ || last_kicker_->ours != kicker.ours || last_kicker_->unum != kicker.unum) {
    before_last_kicker_ = last_kicker_;
    last_kicker_ = kicker;
  }
}

void WorldModel::note_touches(const rcss::sensors::SenseBody& body) {
  const bool tackled = last_body_ && body.tackle && last_body_->tackle &&
                       body.tackle->count > last_body_->tackle->count;
  const bool kicked = (last_body_ && body.kick_count > last_body_->kick_count) || tackled;
  if (kicked) {
    note_kicker({true, unum_});
    if (kick_sent_in_set_play_) {
      set_play_taker_ = unum_;
      taker_dashes_ = body.dash_count;
      taker_since_step_ = steps_;
    } else if (set_play_taker_ != unum_) {
      set_play_taker_ = 0;
    }
  }
  kick_sent_in_set_play_ = false;
  if (ball_.seen_step == steps_) {
    // A kick or tackle the see shows was made a cycle ago, from where the
    // ball was before it moved.
    const double moved = ball_.velocity.norm() / server_.ball_decay + 0.5;
    const auto seen_now = [&](const Track& track) { return track.seen_step == steps_; };
    const auto distance = [&](const Track& track) {
      return (track.position - ball_.position).norm();
    };
    const auto played = [&](const Track& track) {
      const double reach = track.tackling ? server_.tackle_dist
                                          : type(track.type).kickable_area(server_);
      return seen_now(track) && track.kicked && distance(track) <= reach + moved;
    };
    const auto controls = [&](const Track& track) {
      return seen_now(track) && distance(track) <= type(track.type).kickable_area(server_);
    };
    bool opponent_played = false;
    bool opponent_controls = false;
    for (std::size_t i = 0; i < opponents_.size(); ++i) {
      if (played(opponents_[i])) {
        opponent_played = true;
        note_kicker({false, static_cast<int>(i) + 1});
      }
      opponent_controls = opponent_controls || controls(opponents_[i]);
    }
    for (std::size_t i = 0; i < teammates_.size(); ++i) {
      const int unum = static_cast<int>(i) + 1;
      if (unum == unum_) {
        continue;
      }
      if (!opponent_played && played(teammates_[i])) {
        note_kicker({true, unum});
      }
      if (unum != set_play_taker_ && (played(teammates_[i]) || controls(teammates_[i]))) {
        set_play_taker_ = 0;
      }
    }
    if (opponent_played || opponent_controls) {
      set_play_taker_ = 0;
    }
  }
  if (set_play_taker_ != 0 && steps_ - taker_since_step_ > kSetPlayTakerSteps) {
    set_play_taker_ = 0;
  }
}

void WorldModel::predict_self(const rcss::sensors::SenseBody& body) {
  const rcss::params::PlayerType& own = self_type();
  if (pending_turn_) {
    const double moment = std::clamp(*pending_turn_, server_.minmoment, server_.maxmoment);
    body_ = normalize_rad(body_ + deg_to_rad(moment) / (1.0 + own.inertia_moment *
                                                                  velocity_.norm()));
  }
  // The neck we commanded, unless the reported head_angle contradicts it.
  double neck = rad_to_deg(neck_);
  if (pending_neck_) {
    neck = std::clamp(neck + std::clamp(*pending_neck_, server_.minneckmoment,
                                        server_.maxneckmoment),
                      server_.minneckang, server_.maxneckang);
  }
  // head_angle is truncated towards zero (and the server's degree/radian
  // round trip may drop just below an integer): keep our own value while it
  // is within a degree of the report.
  if (body.head_angle && std::fabs(neck - *body.head_angle) > 1.0 + 1e-6) {
    neck = std::clamp(*body.head_angle, server_.minneckang,
                      server_.maxneckang);
  }
  neck_ = deg_to_rad(neck);

  const double head = body_ + neck_;
  const double speed_direction = finite(body.speed_direction) ? *body.speed_direction : 0.0;
  velocity_ = std::isfinite(body.speed) && std::fabs(body.speed) <= kMaxSeenDistance
                  ? polar(body.speed, head + deg_to_rad(speed_direction))
                  : Eigen::Vector2d::Zero();
  if (pending_move_ && move_allowed()) {
    position_ = *pending_move_;
    self_seen_step_ = steps_;
  } else {
    // The reported velocity is the one after decay: the step moved us by
    // velocity / player_decay — unless a collision then reversed and damped
    // it (the push apart is not modelled).
    const bool collided = body.collision && (body.collision->ball || body.collision->player);
    position_ += velocity_ / (own.player_decay * (collided ? kCollisionVelocityFactor : 1.0));
  }
}

void WorldModel::predict_ball() {
  if (ball_.seen_time < 0) {
    return;
  }
  Eigen::Vector2d velocity = ball_.velocity;
  const rcss::params::PlayerType& own = self_type();
  const Eigen::Vector2d to_ball = ball_.position - position_;
  if (pending_kick_ && to_ball.norm() <= own.kickable_area(server_)) {
    // The kick model (spec §5.5) without its noise.
    const double power = std::clamp(pending_kick_->power, server_.minpower, server_.maxpower);
    const double dir_diff = std::fabs(normalize_rad(angle_of(to_ball) - body_));
    const double dist_ball = to_ball.norm() - own.player_size - server_.ball_size;
    const double effective =
        power * own.kick_power_rate *
        (1.0 - 0.25 * dir_diff / rcss::geometry::kPi - 0.25 * dist_ball / own.kickable_margin);
    Eigen::Vector2d accel =
        polar(effective, body_ + deg_to_rad(std::clamp(pending_kick_->direction,
                                                       server_.minmoment, server_.maxmoment)));
    if (accel.norm() > server_.ball_accel_max) {
      accel *= server_.ball_accel_max / accel.norm();
    }
    velocity += accel;
    if (velocity.norm() > server_.ball_speed_max) {
      velocity *= server_.ball_speed_max / velocity.norm();
    }
  }
  ball_.position += velocity;
  ball_.velocity = velocity * server_.ball_decay;
}

void WorldModel::on_see(const rcss::sensors::See& see) {
  time_ = see.time;
  ++sees_;
  std::optional<Localizer::Prior> prior;
  if (self_seen_step_ >= 0 && head_fixed_) {
    const auto age = static_cast<double>(steps_ - self_seen_step_);
    prior = Localizer::Prior{position_, body_ + neck_, 1.0 + 0.5 * age, 0.1 + 0.05 * age};
  }
  last_fix_ = Localizer::locate(see, side_, server_, prior);
  if (last_fix_) {
    position_ = last_fix_->position;
    body_ = normalize_rad(last_fix_->head - neck_);
    self_seen_step_ = steps_;
    head_fixed_ = true;
  }
  const double head = body_ + neck_;
  unknown_teammates_.clear();
  unknown_opponents_.clear();
  bool ball_seen = false;
  for (const rcss::sensors::SeenObject& object : see.objects) {
    if (object.kind == rcss::sensors::ObjectKind::Ball) {
      ball_seen = true;
      see_ball(object, head);
    } else if (object.kind == rcss::sensors::ObjectKind::Player) {
      see_player(object, head);
    }
  }
  if (!ball_seen && ball_.seen_time >= 0 && last_fix_) {
    // The server shows the ball whenever it is in the view cone or within
    // visible_distance: if we expected it there, it is not where we think.
    const Eigen::Vector2d to_ball = ball_.position - position_;
    const double cone =
        deg_to_rad(rcss::commands::synch_see_view_angle(server_.visible_angle, view_width_)) * 0.5;
    const double off = std::fabs(normalize_rad(angle_of(to_ball) - head));
    if (to_ball.norm() < server_.visible_distance * 0.8 ||
        off < cone - deg_to_rad(kLostBallConeMarginDeg)) {
      ball_lost_ = true;
    }
  }
}

void WorldModel::see_ball(const rcss::sensors::SeenObject& seen, double head) {
  if (!placeable(seen)) {
    return;
  }
  const Eigen::Vector2d relative = polar(*seen.distance, head + deg_to_rad(*seen.direction));
  const Eigen::Vector2d position = position_ + relative;
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  if (finite(seen.dist_change) && finite(seen.dir_change)) {
    velocity = velocity_from_changes(relative, *seen.dist_change, *seen.dir_change, velocity_);
  } else if (ball_observed_step_ >= 0 && steps_ > ball_observed_step_ &&
             steps_ - ball_observed_step_ <= kDifferenceSteps) {
    // p1 − p0 = v0·(1 + d + … + d^(k−1)) and v1 = v0·d^k.
    const double decay = server_.ball_decay;
    const auto k = static_cast<int>(steps_ - ball_observed_step_);
    const double travel = (1.0 - std::pow(decay, k)) / (1.0 - decay);
    const Eigen::Vector2d v0 = (position - ball_observed_) / travel;
    if (v0.norm() <= server_.ball_speed_max) {
      velocity = v0 * std::pow(decay, k);
    }
  } else if ((ball_.position - position).norm() < 1.0) {
    velocity = ball_.velocity;
  }
  ball_.position = position;
  ball_.velocity = velocity;
  ball_.seen_time = time_;
  ball_.seen_step = steps_;
  ball_lost_ = false;
  ball_observed_ = position;
  ball_observed_step_ = steps_;
}

WorldModel::Track* WorldModel::match_track(std::optional<bool> ours,
                                           const Eigen::Vector2d& position) {
  Track* best = nullptr;
  double best_distance = 0.0;
  const auto consider = [&](std::array<Track, 11>& team, bool team_ours) {
    for (std::size_t i = 0; i < team.size(); ++i) {
      Track& track = team[i];
      if (track.seen_time < 0 || track.seen_see == sees_ ||
          (team_ours && static_cast<int>(i) + 1 == unum_)) {
        continue;
      }
      const long age = steps_ - track.seen_step;
      if (age > config_.match_max_age) {
        continue;
      }
      const double gate = config_.match_distance +
                          type(track.type).player_speed_max * static_cast<double>(age);
      const double distance = (track.position - position).norm();
      if (distance <= gate && (best == nullptr || distance < best_distance)) {
        best = &track;
        best_distance = distance;
      }
    }
  };
  if (!ours || *ours) {
    consider(teammates_, true);
  }
  if (!ours || !*ours) {
    consider(opponents_, false);
  }
  return best;
}

void WorldModel::see_player(const rcss::sensors::SeenObject& seen, double head) {
  if (!placeable(seen)) {
    return;
  }
  const Eigen::Vector2d relative = polar(*seen.distance, head + deg_to_rad(*seen.direction));
  const Eigen::Vector2d position = position_ + relative;
  const std::optional<bool> ours =
      seen.team ? std::optional<bool>(*seen.team == team_name_) : std::nullopt;

  Track* track = nullptr;
  if (ours && seen.unum && valid_unum(*seen.unum)) {
    if (*ours && *seen.unum == unum_) {
      return;
    }
    track = &(*ours ? teammates_ : opponents_)[static_cast<std::size_t>(*seen.unum - 1)];
  } else {
    track = match_track(ours, position);
  }
  if (track == nullptr) {
    if (ours) {
      Track unknown;
      unknown.position = position;
      unknown.seen_time = time_;
      unknown.seen_step = steps_;
      unknown.seen_see = sees_;
      (*ours ? unknown_teammates_ : unknown_opponents_).push_back(unknown);
    }
    return;
  }
  if (finite(seen.dist_change) && finite(seen.dir_change)) {
    track->velocity =
        velocity_from_changes(relative, *seen.dist_change, *seen.dir_change, velocity_);
  } else if ((track->position - position).norm() > config_.match_distance) {
    track->velocity.setZero();
  }
  if (finite(seen.body_direction)) {
    track->body = normalize_rad(head + deg_to_rad(*seen.body_direction));
  }
  if (seen.goalie) {
    track->goalie = true;
  }
  track->kicked = seen.kicking || (seen.tackling && !track->tackling);
  track->tackling = seen.tackling;
  track->position = position;
  track->seen_time = time_;
  track->seen_step = steps_;
  track->seen_see = sees_;
}

void WorldModel::on_hear(const rcss::sensors::Hear& hear) {
  if (hear.source == rcss::sensors::HearSource::Referee) {
    on_referee(hear.message);
  }
}

void WorldModel::on_referee(const std::string& message) {
  // A goal is announced as goal_l_N / goal_r_N, N the scorer's new score.
  const std::string_view text = message;
  for (const rcss::Side scorer : {rcss::Side::Left, rcss::Side::Right}) {
    const std::string_view prefix = scorer == rcss::Side::Left ? "goal_l_" : "goal_r_";
    if (text.starts_with(prefix)) {
      int score = 0;
      for (const char c : text.substr(prefix.size())) {
        if (c < '0' || c > '9') {
          return;
        }
        score = std::min(score * 10 + (c - '0'), 1000000);
      }
      play_mode_ = scorer == rcss::Side::Left ? rcss::PlayMode::GoalL : rcss::PlayMode::GoalR;
      (scorer == side_ ? our_score_ : their_score_) = score;
      return;
    }
  }
  if (const std::optional<rcss::PlayMode> mode = rcss::play_mode_from_string(text)) {
    if (*mode == rcss::PlayMode::PlayOn && our_set_play(play_mode_, side_) &&
        set_play_taker_ != unum_) {
      // A team-mate took the kick: the one nearest the ball, unless we are
      // (then our own kick counter names us, note_touches()).
      double nearest = (position_ - ball_.position).norm();
      for (std::size_t i = 0; i < teammates_.size(); ++i) {
        const int unum = static_cast<int>(i) + 1;
        const double distance = (teammates_[i].position - ball_.position).norm();
        if (unum != unum_ && teammates_[i].seen_time >= 0 && distance < nearest) {
          nearest = distance;
          set_play_taker_ = unum;
          taker_since_step_ = steps_;
        }
      }
    } else if (*mode != rcss::PlayMode::PlayOn && *mode != play_mode_) {
      set_play_taker_ = 0;
    }
    play_mode_ = *mode;
    if (*mode == rcss::PlayMode::KickOffL || *mode == rcss::PlayMode::KickOffR) {
      place_ball_for_kick_off();
      last_kicker_.reset();
      before_last_kicker_.reset();
    }
  }
}

void WorldModel::place_ball_for_kick_off() {
  // The referee centres the ball for every kick-off (rcssserver's kickOff),
  // mostly unseen: at half time it was elsewhere, after a goal in the net,
  // and a robot that kept the old sighting ran for it (issue 11: the second
  // half's taker, always the right team's, ran the wrong way first).
  ball_.position = Eigen::Vector2d::Zero();
  ball_.velocity = Eigen::Vector2d::Zero();
  ball_.seen_time = time_;
  ball_.seen_step = steps_;
  ball_lost_ = false;
}

void WorldModel::on_type_change(const rcss::sensors::ChangePlayerType& change) {
  if (!valid_unum(change.unum)) {
    return;
  }
  const auto index = static_cast<std::size_t>(change.unum - 1);
  if (change.goalie) {
    const bool ours = change.side == side_;
    (ours ? teammates_ : opponents_)[index].goalie = true;
    return;
  }
  if (change.type) {
    teammates_[index].type = *change.type;
  } else {
    // An opponent changed to a type the server does not tell.
    opponents_[index].type = 0;
  }
}

bool WorldModel::receive_ball(int cycle, const Eigen::Vector2d& position,
                              const Eigen::Vector2d& velocity) {
  if (cycle <= ball_.seen_time || cycle > time_ || !position.allFinite() ||
      !velocity.allFinite()) {
    return false;
  }
  Eigen::Vector2d p = position;
  Eigen::Vector2d v = velocity;
  for (int t = cycle; t < time_; ++t) {
    p += v;
    v *= server_.ball_decay;
  }
  ball_.position = p;
  ball_.velocity = v;
  ball_.seen_time = cycle;
  ball_.seen_step = steps_ - (time_ - cycle);
  ball_lost_ = false;
  return true;
}

bool WorldModel::receive_player(bool teammate, int unum, int cycle,
                                const Eigen::Vector2d& position) {
  if (!valid_unum(unum) || (teammate && unum == unum_) || cycle > time_ ||
      !position.allFinite()) {
    return false;
  }
  Track& track = (teammate ? teammates_ : opponents_)[static_cast<std::size_t>(unum - 1)];
  if (cycle <= track.seen_time) {
    return false;
  }
  track.position = position;
  track.velocity.setZero();
  track.seen_time = cycle;
  track.seen_step = steps_ - (time_ - cycle);
  return true;
}

double WorldModel::confidence(long seen_step) const {
  if (seen_step < 0) {
    return 0.0;
  }
  return std::pow(config_.confidence_decay, static_cast<double>(steps_ - seen_step));
}

PlayerEstimate WorldModel::export_track(const Track& track) const {
  PlayerEstimate estimate;
  estimate.position = track.position;
  estimate.type = track.type;
  estimate.stamina = track.stamina;
  estimate.seen_cycle = track.seen_time;
  estimate.velocity = track.velocity;
  if (track.body) {
    estimate.body_deg = rad_to_deg(*track.body);
  }
  estimate.goalie = track.goalie;
  estimate.confidence = confidence(track.seen_step);
  return estimate;
}

WorldState WorldModel::state() const {
  WorldState s;
  s.cycle = time_;
  s.self_unum = unum_;
  s.stamina_max = server_.stamina_max;
  for (std::size_t i = 0; i < teammates_.size(); ++i) {
    s.teammates[i] = export_track(teammates_[i]);
    s.opponents[i] = export_track(opponents_[i]);
  }
  PlayerEstimate& self = s.teammates[static_cast<std::size_t>(unum_ - 1)];
  self.position = position_;
  self.velocity = velocity_;
  self.body_deg = rad_to_deg(body_);
  self.stamina = stamina_;
  self.goalie = goalie_;
  self.seen_cycle = self_seen_step_ >= 0 || sensed_body_ ? time_ : -1;
  self.confidence = confidence(self_seen_step_);

  s.ball.position = ball_.position;
  s.ball.velocity = ball_.velocity;
  s.ball.seen_cycle = ball_.seen_time;
  s.ball.confidence = ball_lost_ ? 0.0 : confidence(ball_.seen_step);

  s.self_body_deg = rad_to_deg(body_);
  s.self_neck_deg = rad_to_deg(neck_);
  s.self_velocity = velocity_;
  s.self_goalie = goalie_;
  s.side = side_;
  s.play_mode = play_mode_;
  s.self_effort = effort_;
  s.self_stamina_capacity = capacity_;
  s.self_confidence = self.confidence;
  s.view_width = view_width_;
  s.view_quality = view_quality_;
  s.kickable_area = self_type().kickable_area(server_);
  s.our_score = our_score_;
  s.their_score = their_score_;
  s.set_play_taker = set_play_taker_;
  s.self_may_touch_ball = set_play_taker_ != unum_ || !last_body_ ||
                          last_body_->dash_count <= taker_dashes_;
  s.catch_is_back_pass = last_kicker_ && last_kicker_->ours &&
                         !(last_kicker_->unum == unum_ && before_last_kicker_ &&
                           !before_last_kicker_->ours);
  if (last_body_) {
    const rcss::sensors::SenseBody& b = *last_body_;
    s.counters = {b.kick_count,
                  b.dash_count,
                  b.turn_count,
                  b.say_count,
                  b.turn_neck_count.value_or(-1),
                  b.catch_count.value_or(-1),
                  b.move_count.value_or(-1),
                  b.change_view_count.value_or(-1)};
    s.tackle_expires = b.tackle ? b.tackle->expires : 0;
    s.collided = b.collision && (b.collision->ball || b.collision->player || b.collision->post);
  }
  for (const Track& track : unknown_teammates_) {
    s.unknown_teammates.push_back(export_track(track));
  }
  for (const Track& track : unknown_opponents_) {
    s.unknown_opponents.push_back(export_track(track));
  }
  s.high_level = HighLevelWorldModel(server_, types_, dash_models_).analyse(s);
  return s;
}

}  // namespace hamr::agent::world
