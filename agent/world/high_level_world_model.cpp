#include "agent/world/high_level_world_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <utility>
#include <vector>

#include "rcss/geometry/angles.hpp"

namespace hamr::agent::world {

namespace {

using rcss::PlayMode;

bool usable(const PlayerEstimate& player) {
  return player.known() && player.confidence >= HighLevelWorldModel::kMinConfidence;
}

bool usable(const BallEstimate& ball) {
  return ball.known() && ball.confidence >= HighLevelWorldModel::kMinConfidence;
}

// The second element of `xs` in the order `before` (the second-last
// defender), or the only one, or nothing.
template <typename Before>
std::optional<double> second(std::vector<double> xs, Before before) {
  if (xs.empty()) {
    return std::nullopt;
  }
  std::sort(xs.begin(), xs.end(), before);
  return xs.size() >= 2 ? xs[1] : xs[0];
}

}  // namespace

HighLevelWorldModel::HighLevelWorldModel(const rcss::params::ServerParams& server,
                                         std::span<const rcss::params::PlayerType> types)
    : server_(server), types_(types),
      default_type_(rcss::params::PlayerType::from_defaults(server)) {}

HighLevelWorldModel::HighLevelWorldModel(const rcss::params::ServerParams& server,
                                         std::span<const rcss::params::PlayerType> types,
                                         std::span<const DashModel> dash_models)
    : HighLevelWorldModel(server, types) {
  if (dash_models.size() == types.size()) {
    dash_models_ = dash_models;
  }
}

std::vector<HighLevelWorldModel::DashModel> HighLevelWorldModel::dash_models(
    const rcss::params::ServerParams& server, std::span<const rcss::params::PlayerType> types) {
  const HighLevelWorldModel model(server, types);
  std::vector<DashModel> models;
  models.reserve(types.size());
  for (const auto& type : types) {
    models.push_back(model.dash_model(type));
  }
  return models;
}

const rcss::params::PlayerType& HighLevelWorldModel::type(int id) const {
  if (id >= 0 && static_cast<std::size_t>(id) < types_.size()) {
    return types_[static_cast<std::size_t>(id)];
  }
  return types_.empty() ? default_type_ : types_[0];
}

HighLevelWorldModel::DashModel HighLevelWorldModel::dash_model(
    const rcss::params::PlayerType& type) const {
  DashModel model;
  model.kickable = type.kickable_area(server_);
  const double accel = std::min(server_.max_dash_power * type.dash_power_rate * type.effort_max,
                                server_.player_accel_max);
  double speed = 0.0;
  for (std::size_t n = 1; n < model.dash_reach.size(); ++n) {
    speed = std::min(speed + accel, type.player_speed_max);
    model.dash_reach[n] = model.dash_reach[n - 1] + speed;
    model.reach_grows = model.reach_grows && model.dash_reach[n] >= model.dash_reach[n - 1];
    speed *= type.player_decay;
  }
  return model;
}

HighLevelWorldModel::BallPath HighLevelWorldModel::ball_path(const BallEstimate& ball) const {
  BallPath path;
  path[0] = ball.position;
  Eigen::Vector2d velocity = ball.velocity;
  for (std::size_t k = 1; k < path.size(); ++k) {
    path[k] = path[k - 1] + velocity;
    velocity *= server_.ball_decay;
  }
  return path;
}

HighLevelWorldModel::Interception HighLevelWorldModel::intercept(
    const Eigen::Vector2d& position, const Eigen::Vector2d& velocity, std::optional<double> body,
    const rcss::params::PlayerType& type, const BallEstimate& ball) const {
  return intercept(position, velocity, body, type, dash_model(type), ball_path(ball));
}

HighLevelWorldModel::Interception HighLevelWorldModel::intercept(
    const Eigen::Vector2d& position, const Eigen::Vector2d& velocity, std::optional<double> body,
    const rcss::params::PlayerType& type, const DashModel& dash, const BallPath& path,
    int give_up) const {
  const double kickable = dash.kickable;
  Interception result;
  if ((path[0] - position).norm() <= kickable) {
    result.cycles = 0;
    result.point = path[0];
    return result;
  }
  const double max_turn =
      rcss::geometry::kPi / (1.0 + type.inertia_moment * velocity.norm());
  Eigen::Vector2d drift = position;
  Eigen::Vector2d player_velocity = velocity;
  const int last = std::min(give_up, HighLevelState::kUnreachable);
  for (int k = 1; k < last; ++k) {
    const Eigen::Vector2d& ball_position = path[static_cast<std::size_t>(k)];
    drift += player_velocity;
    player_velocity *= type.player_decay;
    const Eigen::Vector2d to_ball = ball_position - drift;
    const double distance = to_ball.norm();
    if (dash.reach_grows && distance - kickable > dash.dash_reach[static_cast<std::size_t>(k)]) {
      continue;
    }
    int turns = 0;
    if (body && distance > kickable) {
      const double off = std::fabs(
          rcss::geometry::normalize_rad(rcss::geometry::angle_of(to_ball) - *body));
      if (off > std::asin(std::min(1.0, kickable / distance))) {
        turns = off > max_turn ? 2 : 1;
      }
    }
    const int dashes = k - turns;
    if (dashes >= 0 &&
        distance - kickable <= dash.dash_reach[static_cast<std::size_t>(dashes)]) {
      result.cycles = k;
      result.point = ball_position;
      return result;
    }
  }
  return result;
}

PlaySituation HighLevelWorldModel::situation(PlayMode mode, rcss::Side side) {
  const auto named = rcss::mode_side(mode);
  // The side the suffix names is us, except that infringements name the
  // offender and the other side gets the free kick.
  const bool ours =
      named && (named->side == side) != (named->role == rcss::ModeRole::Offender);
  const auto pick = [ours](PlaySituation us, PlaySituation them) { return ours ? us : them; };
  using S = PlaySituation;
  switch (mode) {
    case PlayMode::BeforeKickOff:
    case PlayMode::FirstHalfOver:
      return S::BeforeKickOff;
    case PlayMode::TimeOver:
      return S::TimeOver;
    case PlayMode::KickOffL:
    case PlayMode::KickOffR:
      return pick(S::KickOffUs, S::KickOffThem);
    case PlayMode::KickInL:
    case PlayMode::KickInR:
      return pick(S::KickInUs, S::KickInThem);
    case PlayMode::FreeKickL:
    case PlayMode::FreeKickR:
    case PlayMode::IndirectFreeKickL:
    case PlayMode::IndirectFreeKickR:
      return pick(S::FreeKickUs, S::FreeKickThem);
    case PlayMode::CornerKickL:
    case PlayMode::CornerKickR:
      return pick(S::CornerKickUs, S::CornerKickThem);
    case PlayMode::GoalKickL:
    case PlayMode::GoalKickR:
      return pick(S::GoalKickUs, S::GoalKickThem);
    case PlayMode::GoalL:
    case PlayMode::GoalR:
      return pick(S::GoalUs, S::GoalThem);
    case PlayMode::PenaltyKickL:
    case PlayMode::PenaltyKickR:
    case PlayMode::PenaltySetupL:
    case PlayMode::PenaltySetupR:
    case PlayMode::PenaltyReadyL:
    case PlayMode::PenaltyReadyR:
    case PlayMode::PenaltyTakenL:
    case PlayMode::PenaltyTakenR:
    case PlayMode::PenaltyMissL:
    case PlayMode::PenaltyMissR:
    case PlayMode::PenaltyScoreL:
    case PlayMode::PenaltyScoreR:
      return pick(S::PenaltyUs, S::PenaltyThem);
    case PlayMode::OffsideL:
    case PlayMode::OffsideR:
    case PlayMode::FoulChargeL:
    case PlayMode::FoulChargeR:
    case PlayMode::FoulPushL:
    case PlayMode::FoulPushR:
    case PlayMode::FoulMultipleAttackL:
    case PlayMode::FoulMultipleAttackR:
    case PlayMode::FoulBallOutL:
    case PlayMode::FoulBallOutR:
    case PlayMode::BackPassL:
    case PlayMode::BackPassR:
    case PlayMode::FreeKickFaultL:
    case PlayMode::FreeKickFaultR:
    case PlayMode::CatchFaultL:
    case PlayMode::CatchFaultR:
    case PlayMode::IllegalDefenseL:
    case PlayMode::IllegalDefenseR:
      return pick(S::FreeKickUs, S::FreeKickThem);
    case PlayMode::Null:
    case PlayMode::PlayOn:
    case PlayMode::DropBall:
    case PlayMode::Pause:
    case PlayMode::HumanJudge:
      return S::PlayOn;
  }
  return S::PlayOn;
}

double HighLevelWorldModel::offside_line(const WorldState& state) {
  std::vector<double> xs;
  for (const PlayerEstimate& opponent : state.opponents) {
    if (usable(opponent)) {
      xs.push_back(opponent.position.x());
    }
  }
  for (const PlayerEstimate& opponent : state.unknown_opponents) {
    if (usable(opponent)) {
      xs.push_back(opponent.position.x());
    }
  }
  double line = second(std::move(xs), std::greater<>()).value_or(0.0);
  if (usable(state.ball)) {
    line = std::max(line, state.ball.position.x());
  }
  return std::max(line, 0.0);
}

double HighLevelWorldModel::defense_line(const WorldState& state) {
  std::vector<double> xs;
  for (std::size_t i = 0; i < state.teammates.size(); ++i) {
    const bool self = static_cast<int>(i) + 1 == state.self_unum;
    if (self || usable(state.teammates[i])) {
      xs.push_back(state.teammates[i].position.x());
    }
  }
  for (const PlayerEstimate& teammate : state.unknown_teammates) {
    if (usable(teammate)) {
      xs.push_back(teammate.position.x());
    }
  }
  double line = second(std::move(xs), std::less<>()).value_or(0.0);
  if (usable(state.ball)) {
    line = std::min(line, state.ball.position.x());
  }
  return std::min(line, 0.0);
}

int HighLevelWorldModel::deepest_attacker(const WorldState& state) {
  int deepest = 0;
  double x = 0.0;
  for (std::size_t i = 0; i < state.opponents.size(); ++i) {
    const PlayerEstimate& opponent = state.opponents[i];
    if (usable(opponent) && !opponent.goalie && (deepest == 0 || opponent.position.x() < x)) {
      deepest = static_cast<int>(i) + 1;
      x = opponent.position.x();
    }
  }
  return deepest;
}

HighLevelState HighLevelWorldModel::analyse(const WorldState& state) const {
  HighLevelState result;
  result.situation = situation(state.play_mode, state.side);
  result.offside_line = offside_line(state);
  result.defense_line = defense_line(state);
  result.deepest_attacker = deepest_attacker(state);
  if (!usable(state.ball)) {
    return result;
  }
  const PlayerEstimate& self = state.self();
  result.ball_kickable = (state.ball.position - self.position).norm() <= state.kickable_area;

  // Shared by every player asked about below: the ball's path, and one
  // dash model per player type (the constructor's table, or worked out here
  // once per type met).
  const BallPath path = ball_path(state.ball);
  std::vector<std::pair<const rcss::params::PlayerType*, DashModel>> models;
  const auto reach = [&](const PlayerEstimate& player, const Eigen::Vector2d& velocity,
                         std::optional<double> body, int give_up) {
    const rcss::params::PlayerType& player_type = type(player.type);
    if (!dash_models_.empty()) {
      // type() took types_[id], or types_[0] for an unknown id.
      const auto slot = static_cast<std::size_t>(&player_type - types_.data());
      return intercept(player.position, velocity, body, player_type, dash_models_[slot], path,
                       give_up);
    }
    auto model = std::find_if(models.begin(), models.end(),
                              [&](const auto& entry) { return entry.first == &player_type; });
    if (model == models.end()) {
      models.emplace_back(&player_type, dash_model(player_type));
      model = models.end() - 1;
    }
    return intercept(player.position, velocity, body, player_type, model->second, path, give_up);
  };

  const Interception own = reach(self, state.self_velocity,
                                 rcss::geometry::deg_to_rad(state.self_body_deg),
                                 HighLevelState::kUnreachable);
  result.self_cycles = own.cycles;
  result.self_intercept = own.point;
  // A set play's taker may not play the ball again before another player
  // has (WorldState::set_play_taker): the team's fastest is someone else.
  if (state.set_play_taker != state.self_unum) {
    result.fastest_teammate = state.self_unum;
    result.teammate_cycles = own.cycles;
  }
  for (std::size_t i = 0; i < state.teammates.size(); ++i) {
    const int unum = static_cast<int>(i) + 1;
    const PlayerEstimate& mate = state.teammates[i];
    if (unum == state.self_unum || unum == state.set_play_taker || !usable(mate)) {
      continue;
    }
    const std::optional<double> body =
        mate.body_deg ? std::optional(rcss::geometry::deg_to_rad(*mate.body_deg)) : std::nullopt;
    // Only a team-mate faster than the best so far changes the answer.
    const Interception mine = reach(mate, mate.velocity, body, result.teammate_cycles);
    if (mine.cycles < result.teammate_cycles) {
      result.teammate_cycles = mine.cycles;
      result.fastest_teammate = unum;
    }
  }
  for (std::size_t i = 0; i < state.opponents.size(); ++i) {
    const PlayerEstimate& opponent = state.opponents[i];
    if (!usable(opponent)) {
      continue;
    }
    // The server does not tell opponents' types (type 0 unless a team-mate
    // knows better); their body is ignored, so no turn is charged.
    const Interception theirs =
        reach(opponent, opponent.velocity, std::nullopt, result.opponent_cycles);
    if (theirs.cycles < result.opponent_cycles) {
      result.opponent_cycles = theirs.cycles;
      result.fastest_opponent = static_cast<int>(i) + 1;
    }
  }
  if (result.teammate_cycles < result.opponent_cycles) {
    result.possession = Possession::Us;
  } else if (result.opponent_cycles < result.teammate_cycles) {
    result.possession = Possession::Them;
  }
  return result;
}

}  // namespace hamr::agent::world
