#include "tests/support/scripted_player.hpp"

#include <cmath>
#include <utility>
#include <variant>

#include <fmt/format.h>

#include "rcss/commands/player_command.hpp"
#include "rcss/params/server_params.hpp"
#include "rcss/sensors/server_message.hpp"

namespace hamr::test_support {

namespace sensors = rcss::sensors;
namespace commands = rcss::commands;
using commands::to_string;

namespace {

// The player's own kickable distance with default parameters and type 0:
// player_size + ball_size + kickable_margin, less a little for noise.
constexpr double kKickable = 0.3 + 0.085 + 0.7 - 0.05;

// Formation spots in the own-team frame (x < 0 is the own half).
constexpr double kSpots[11][2] = {{-50, 0},  {-35, -20}, {-35, -7}, {-35, 7}, {-35, 20},
                                  {-20, -15}, {-20, 0},  {-20, 15}, {-8, -20}, {-8, 0},
                                  {-8, 20}};

const sensors::SeenObject* find(const sensors::See& see, std::string_view name) {
  for (const auto& object : see.objects) {
    if (!object.close && object.name == name && object.direction) {
      return &object;
    }
  }
  return nullptr;
}

}  // namespace

ScriptedPlayer::ScriptedPlayer(std::string team, bool goalie)
    : team_(std::move(team)), goalie_(goalie) {}

std::string ScriptedPlayer::init_message() const {
  return fmt::format("(init {} (version 19){})", team_, goalie_ ? " (goalie)" : "");
}

bool ScriptedPlayer::may_move() const {
  return play_mode_ == "before_kick_off" || play_mode_.starts_with("goal_l") ||
         play_mode_.starts_with("goal_r");
}

std::optional<std::string> ScriptedPlayer::on_message(std::string_view text) {
  auto message = sensors::parse_server_message(text);
  if (!message) {
    return std::nullopt;
  }
  if (const auto* init = std::get_if<sensors::PlayerInitReply>(&*message)) {
    unum_ = init->unum;
    side_ = init->side;
    play_mode_ = init->play_mode_name;
    return std::nullopt;
  }
  if (const auto* hear = std::get_if<sensors::Hear>(&*message)) {
    if (hear->source == sensors::HearSource::Referee) {
      play_mode_ = hear->message;
      moved_ = false;
      if (play_mode_ == "time_over") {
        finished_ = true;
        return to_string(commands::Bye{});
      }
    }
    return std::nullopt;
  }
  if (const auto* body = std::get_if<sensors::SenseBody>(&*message)) {
    last_time_ = body->time;
    fresh_see_ = false;
    return std::nullopt;
  }
  if (const auto* params = std::get_if<sensors::ServerParamMessage>(&*message)) {
    if (auto server = rcss::params::ServerParams::from_message(params->value)) {
      synchronous_ = server->synch_mode;
    }
    return std::nullopt;
  }
  if (auto* see = std::get_if<sensors::See>(&*message)) {
    see_ = std::move(*see);
    fresh_see_ = true;
    // Without (think) (a real-time server) act on every see.
    if (!synchronous_) {
      auto command = decide();
      if (!command.empty()) {
        return command;
      }
    }
    return std::nullopt;
  }
  if (std::holds_alternative<sensors::Think>(*message)) {
    std::string reply = decide();
    // The goalie greets its team every 100 cycles of play (say counts).
    if (goalie_ && last_time_ > 0 && last_time_ % 100 == 0 && last_said_ != last_time_) {
      last_said_ = last_time_;
      reply += to_string(commands::Say{"hamr"});
    }
    return reply + to_string(commands::Done{});
  }
  return std::nullopt;
}

std::string ScriptedPlayer::decide() {
  if (may_move() && !moved_ && unum_ > 0) {
    moved_ = true;
    const auto& spot = kSpots[unum_ - 1];
    return last_command_ = to_string(commands::Move{spot[0], spot[1]});
  }
  if (play_mode_ == "before_kick_off" || play_mode_.starts_with("goal_") || !see_) {
    return {};
  }
  if (!fresh_see_) {
    // Between two sees keep running, but never repeat a turn or a kick.
    return last_command_.starts_with("(dash") ? last_command_ : std::string();
  }
  fresh_see_ = false;
  const auto* ball = find(*see_, "b");
  if (ball == nullptr) {
    return last_command_ = to_string(commands::Turn{60.0});
  }
  const double distance = ball->distance.value_or(100.0);
  if (distance < kKickable) {
    const auto* goal = find(*see_, side_ == rcss::Side::Left ? "g r" : "g l");
    if (goal == nullptr) {
      // The goal is behind us: knock the ball round to the side and follow.
      return last_command_ = to_string(commands::Kick{20.0, 90.0});
    }
    return last_command_ = to_string(commands::Kick{100.0, *goal->direction});
  }
  // The goalie guards its area instead of chasing across the pitch.
  if (goalie_ && distance > 20.0) {
    return last_command_ = std::string();
  }
  if (std::abs(*ball->direction) > 10.0) {
    return last_command_ = to_string(commands::Turn{*ball->direction});
  }
  return last_command_ = to_string(commands::Dash{100.0, std::nullopt});
}

}  // namespace hamr::test_support
